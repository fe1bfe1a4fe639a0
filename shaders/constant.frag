// placeholder: constant.frag (to be written)
