"""Charts (matplotlib imported here only): stability charts in non-dimensional and SI units."""
