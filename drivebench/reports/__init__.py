"""Human-readable outputs: tables, comparisons, regression gates, pictures."""
