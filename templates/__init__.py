"""ftvib.templates."""
