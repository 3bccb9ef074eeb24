"""The locale classification lab: dataset loading, pipelines, report."""
