// placeholder: surface.vert (to be written)
