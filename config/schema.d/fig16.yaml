# schema of figures.fig16 (merged into config/schema.yaml)
$ref: "#/$defs/approximation_figure"
