# Gallery: one folder per paper figure (NN_name/case.yaml + README.md). Filled in by the gallery work.
