"""ftvib.codegen."""
