"""Data augmentation (seed section 6.2): evolved shapes as labelled point clouds, PointNet part
segmentation, and the experiment that measures what the evolved shapes add."""
