// placeholder: lights.glsl (to be written)
