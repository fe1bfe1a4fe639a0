// placeholder: interface.glsl (to be written)
