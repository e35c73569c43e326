// Translation unit so the config library always has one; replaced as sources land.
