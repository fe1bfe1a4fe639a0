// placeholder: marker.frag (to be written)
