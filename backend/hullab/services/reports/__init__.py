"""Reports and exports (issue 13): a hull, a comparison or a validation study as a
self-contained HTML page, the same page as PDF, and its tables as a workbook."""
