"""What the shapes look like: offscreen rendering and contact sheets (``render``), the
light field descriptor (``lfd``) and the diversity selection built on it (``diversity``),
and the ranked galleries (``gallery``)."""
