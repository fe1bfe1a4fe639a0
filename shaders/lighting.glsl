// placeholder: lighting.glsl (to be written)
