# schema of figures.fig04 (merged into config/schema.yaml)
$ref: "#/$defs/curve_figure"
