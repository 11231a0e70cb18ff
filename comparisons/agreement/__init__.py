"""Agreement: sources (models and recordings through one pipeline), metrics, cross-checks, baselines, explanations."""
