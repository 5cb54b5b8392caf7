# schema of figures.fig02 (merged into config/schema.yaml)
$ref: "#/$defs/curve_figure"
