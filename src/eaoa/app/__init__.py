"""The application steps of the commands that turn plans into files: `eaoa.app.outputs` (what
``plan --out`` and ``plot`` write: path CSVs, pictures, ``index.html``) and `eaoa.app.export_job`
(``export``: a request checked, planned and written as a mission or its sorties)."""
