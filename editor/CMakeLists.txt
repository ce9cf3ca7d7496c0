# The level editor lands with its own issue; the model and UI libraries go here.
