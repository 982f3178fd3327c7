"""PointNet part segmentation (Qi et al. 2017) in PyTorch: the network, training, prediction.

The network is PointNet's segmentation architecture: a shared per-point MLP
(1×1 convolutions with batch normalisation) whose last layer is max-pooled into
a global feature, which is concatenated to every point's local features and
passed through a second shared MLP to per-point class scores. The input and
feature transform networks (T-Nets) are left out: FAME's shapes are already
aligned (+Z up, front −Y), which is what they learn to undo. The layer widths
are settings (:class:`Settings`): the defaults are narrower than the paper's
(64, 128, 1024 / 512, 256, 128) so that the augmentation experiment fits a
2-core CPU; the paper's widths are one setting away on a GPU.

Points are normalised per shape as PointNet's data loaders do: centred on
their centroid and scaled so that the farthest point lies at distance 1.
Training draws ``points`` of each shape's points at random at every step and
jitters them (Gaussian, σ = 0.01, clipped at 0.05) and scales them (one factor
per axis in [0.85, 1.15]); points without class (−1) are ignored by the loss.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..errors import FameError
from .classes import NO_CLASS

#: Format tag of a saved model.
FORMAT = "fame-pointnet/1"


def torch_module():
    """PyTorch, or a clear error saying how to install it.

    Raises
    ------
    FameError
        If PyTorch is not installed.
    """
    try:
        import torch
    except ImportError:
        raise FameError("PointNet needs PyTorch, which is not installed: "
                        "pip install -e '.[augment]'") from None
    return torch


def set_threads(threads) -> None:
    """Let PyTorch use ``threads`` CPU threads (``None``: its default)."""
    if threads:
        torch_module().set_num_threads(int(threads))


@dataclass
class Settings:
    """How a network is built and trained.

    Attributes
    ----------
    encoder, head : list of int
        Widths of the shared MLP before the max-pool and of the per-point head.
    steps : int
        Gradient steps (Adam). A fixed number of steps, not of epochs, so
        that training sets of different sizes get the same training.
    batch : int
        Shapes per step.
    points : int
        Points drawn from each shape per step.
    lr : float
        Learning rate; halved at 50% and 75% of the steps.
    """

    encoder: list = field(default_factory=lambda: [64, 128, 256])
    head: list = field(default_factory=lambda: [256, 128])
    steps: int = 400
    batch: int = 16
    points: int = 512
    lr: float = 0.002

    @classmethod
    def from_dict(cls, data: dict | None) -> "Settings":
        """Settings from a config mapping (unknown keys are refused)."""
        data = dict(data or {})
        known = set(cls.__dataclass_fields__)
        unknown = sorted(set(data) - known)
        if unknown:
            raise FameError(f"unknown PointNet setting(s) {', '.join(unknown)}; expected "
                            f"{', '.join(sorted(known))}")
        return cls(**data)


def normalise(points) -> np.ndarray:
    """Centre each shape's points on their centroid and scale them into the unit sphere.

    Parameters
    ----------
    points : (B, N, 3) float
    """
    pts = np.asarray(points, np.float32)
    pts = pts - pts.mean(axis=1, keepdims=True)
    radius = np.linalg.norm(pts, axis=2).max(axis=1)
    return pts / np.maximum(radius, 1e-9)[:, None, None]


def network(classes: int, encoder, head):
    """The PointNet segmentation network (a ``torch.nn.Module``)."""
    torch = torch_module()
    from torch import nn

    def block(cin, cout):
        return nn.Sequential(nn.Conv1d(cin, cout, 1), nn.BatchNorm1d(cout), nn.ReLU())

    class PointNetSegmentation(nn.Module):
        """Shared MLP, max-pooled global feature, per-point head."""

        def __init__(self):
            super().__init__()
            widths = [3, *encoder]
            self.encoder = nn.ModuleList(block(a, b) for a, b in zip(widths, widths[1:]))
            widths = [sum(encoder), *head]
            self.head = nn.Sequential(*(block(a, b) for a, b in zip(widths, widths[1:])),
                                      nn.Conv1d(widths[-1], classes, 1))

        def forward(self, x):  # x: (B, 3, N)
            local = []
            for layer in self.encoder:
                x = layer(x)
                local.append(x)
            glob = x.max(dim=2, keepdim=True).values.expand(-1, -1, x.shape[2])
            return self.head(torch.cat([*local[:-1], glob], dim=1))

    return PointNetSegmentation()


def device_of(name: str | None = None) -> str:
    """``name``, else ``cuda`` when a GPU is present, else ``cpu``."""
    if name:
        return name
    torch = torch_module()
    return "cuda" if torch.cuda.is_available() else "cpu"


def train(points, labels, classes, category: str, settings: Settings, seed: int = 0,
          device: str | None = None, log=None) -> dict:
    """Train a network; returns the model record that :func:`save_model` writes.

    Parameters
    ----------
    points : (B, N, 3) float
        Training shapes, in the project's convention (normalised here).
    labels : (B, N) int
        Their classes (−1 for none).
    classes : list of str
        The class names, in index order.
    """
    import time

    torch = torch_module()
    import torch.nn.functional as F

    dev = device_of(device)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    pts = torch.from_numpy(normalise(points))
    lab = torch.from_numpy(np.asarray(labels, np.int64))
    if not (lab >= 0).any():
        raise FameError("the training shapes have no labelled point")
    net = network(len(classes), settings.encoder, settings.head).to(dev)
    opt = torch.optim.Adam(net.parameters(), lr=settings.lr)
    sched = torch.optim.lr_scheduler.MultiStepLR(
        opt, [settings.steps // 2, 3 * settings.steps // 4], gamma=0.5)
    start, losses = time.perf_counter(), []
    b, n = len(pts), pts.shape[1]
    net.train()
    for step in range(settings.steps):
        idx = rng.choice(b, size=min(settings.batch, b), replace=b < settings.batch)
        pick = torch.from_numpy(np.stack([rng.choice(n, settings.points, replace=n <
                                                     settings.points) for _ in idx]))
        x = torch.gather(pts[idx], 1, pick[..., None].expand(-1, -1, 3))
        y = torch.gather(lab[idx], 1, pick)
        x = x * torch.from_numpy(rng.uniform(0.85, 1.15, (len(idx), 1, 3)).astype(np.float32))
        x = x + torch.from_numpy(np.clip(rng.normal(0, 0.01, x.shape), -0.05, 0.05)
                                 .astype(np.float32))
        opt.zero_grad()
        loss = F.cross_entropy(net(x.transpose(1, 2).to(dev)), y.to(dev), ignore_index=NO_CLASS)
        loss.backward()
        opt.step()
        sched.step()
        losses.append(float(loss.detach()))
        if log and (step + 1) % max(settings.steps // 5, 1) == 0:
            log(f"step {step + 1}/{settings.steps}: loss {np.mean(losses[-20:]):.4f}")
    return {"format": FORMAT, "category": category, "classes": list(classes),
            "settings": asdict(settings), "seed": seed,
            "state": {k: v.cpu() for k, v in net.state_dict().items()},
            "training": {"shapes": b, "seconds": round(time.perf_counter() - start, 2),
                         "final_loss": round(float(np.mean(losses[-20:])), 4), "device": dev}}


def save_model(model: dict, path) -> None:
    """Write a model record with ``torch.save``, atomically."""
    torch = torch_module()

    from ..atomic import atomic_path

    with atomic_path(path) as tmp:
        torch.save(model, tmp)


def load_model(path) -> dict:
    """Read a model record written by :func:`save_model`.

    Raises
    ------
    FameError
        If the file is missing or not a FAME PointNet model.
    """
    from pathlib import Path

    torch = torch_module()

    try:
        model = torch.load(Path(path), map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise FameError("no such file", path) from None
    except Exception as exc:  # torch raises several types for a file that is no model
        raise FameError(f"not a PointNet model file ({type(exc).__name__})", path) from None
    if not isinstance(model, dict) or model.get("format") != FORMAT:
        raise FameError(f"not a FAME PointNet model (format {FORMAT})", path)
    return model


def predict(model: dict, points, batch: int = 64, device: str | None = None) -> np.ndarray:
    """Per-point classes ``(B, N) int`` of shapes ``(B, N, 3)`` (normalised here)."""
    torch = torch_module()

    dev = device_of(device)
    s = model["settings"]
    net = network(len(model["classes"]), s["encoder"], s["head"])
    net.load_state_dict(model["state"])
    net.to(dev).eval()
    pts = normalise(points)
    out = []
    with torch.no_grad():
        for i in range(0, len(pts), batch):
            x = torch.from_numpy(pts[i:i + batch]).transpose(1, 2).to(dev)
            out.append(net(x).argmax(dim=1).cpu().numpy())
    return np.concatenate(out)


def check_classes(names, classes, where=None) -> None:
    """Refuse a set whose classes ``names`` are not all among the model's ``classes``.

    Raises
    ------
    FameError
        Naming both lists.
    """
    unknown = [n for n in names if n not in classes]
    if unknown:
        raise FameError(f"the set's classes ({', '.join(names)}) are not the model's "
                        f"({', '.join(classes)}): {', '.join(unknown)} unknown", where,
                        "label_names")


def matched_labels(labels, names, classes, where=None) -> np.ndarray:
    """A set's labels as indices into ``classes``, matched by name (see :func:`check_classes`)."""
    check_classes(names, classes, where)
    lut = np.array([classes.index(n) for n in names] + [NO_CLASS])
    return lut[np.asarray(labels)]  # index -1 (no class) takes the table's last entry


def metrics(predicted, labels, classes) -> dict:
    """Label accuracy and per-class IoU over the points that have a class.

    ``accuracy`` is the share of labelled points predicted right (all shapes
    together); ``shape_accuracy`` the mean of the shapes' own accuracies;
    ``iou`` per class is intersection over union over all points of the set
    (``None`` for a class neither labelled nor predicted). ``present`` lists
    the classes the labels hold and ``miou`` is the mean IoU over them: a
    set's own classes. A point predicted as a class the set lacks (an arm on
    a chair without arms) counts as wrong; ``absent_predicted`` is the share
    of labelled points so predicted.
    """
    pred, lab = np.asarray(predicted), np.asarray(labels)
    known = lab >= 0
    right = (pred == lab) & known
    per_shape = right.sum(1) / np.maximum(known.sum(1), 1)
    iou, present = {}, []
    for k, name in enumerate(classes):
        inter = int(((pred == k) & (lab == k)).sum())
        union = int((((pred == k) & known) | (lab == k)).sum())
        iou[name] = round(inter / union, 4) if union else None
        if (lab == k).any():
            present.append(name)
    absent = [k for k, name in enumerate(classes) if name not in present]
    return {"accuracy": round(float(right.sum() / max(known.sum(), 1)), 4),
            "shape_accuracy": round(float(per_shape[known.any(1)].mean()), 4)
            if known.any() else None,
            "iou": iou, "present": present,
            "miou": round(float(np.mean([iou[n] for n in present])), 4) if present else None,
            "absent_predicted": round(float((np.isin(pred, absent) & known).sum()
                                            / max(known.sum(), 1)), 4),
            "points": int(known.sum())}
