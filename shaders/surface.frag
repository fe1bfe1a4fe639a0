// placeholder: surface.frag (to be written)
