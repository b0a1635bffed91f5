"""Ground-truth worlds: cell codes, the building generator and map containers."""
