// placeholder: marker.vert (to be written)
