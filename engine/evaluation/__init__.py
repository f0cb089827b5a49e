"""The evaluation layer: dialogue cases, playing and judging them, the oracle, calibration fitting, reports."""
