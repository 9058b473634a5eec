"""ftvib.reports."""
