NAME: x

