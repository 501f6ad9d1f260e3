# raycaster: nothing to build yet (see README.md)
