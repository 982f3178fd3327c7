"""Category functionality models (Hu et al. 2016, seed section 4.1 and Appendix A).

- :mod:`.properties`: point-level properties of a shape or of any subset of its parts.
- :mod:`.scenes`: simulated interactions of training shapes: functional patches and spaces.
- :mod:`.model`: proto-patches, relevance weights, patch prediction and the category score.
"""
