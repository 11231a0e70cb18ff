"""Reports: documents, figures and the bundle writer that moves a finished report into its folder."""
