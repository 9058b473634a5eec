"""The default input file's values as written, for the exact-input tests (paper Sec. 3.1).

Each beam field: its decimal string in the input (``ftvib/data/paper_bridge.toml``) and the
exact factor of its unit to SI (1 kp = 9.80665 N exactly).
"""

PAPER_STRINGS = {
    "span": ("50", "1"),
    "E": ("2.1e10", "9.80665"),
    "G": ("8.1e9", "9.80665"),
    "Jy": ("0.277", "1"),
    "Jz": ("1.654", "1"),
    "Jd": ("6e-5", "1"),
    "CM": ("0.88", "1"),
    "zM": ("1.376", "1"),
    "m": ("2512", "9.80665"),
    "ThetaM": ("1476.6", "9.80665"),
}
