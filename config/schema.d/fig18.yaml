# schema of figures.fig18 (merged into config/schema.yaml)
$ref: "#/$defs/approximation_figure"
