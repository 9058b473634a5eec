"""ftvib.derivation."""
