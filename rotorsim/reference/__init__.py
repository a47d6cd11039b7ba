"""Independent references: the paper's tables, a rotating-beam FE, analytic models."""
