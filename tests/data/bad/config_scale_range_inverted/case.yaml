what: a scale range of placed parts that does not hold a part's own size (low above 1)
workflow:
  config:
    evolution:
      checks:
        scale_range: [1.5, 2.0]
error: scale_range
