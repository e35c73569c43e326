// Translation unit so the core library always has one; replaced as sources land.
