# One executable per geometry; each runs with no arguments.
