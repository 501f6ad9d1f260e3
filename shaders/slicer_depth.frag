// Empty-space skipping for view-aligned planes: the visible bricks' faces that face the camera
// write only their depth (no colour buffer is bound), the nearest visible point along each ray;
// plane fragments in front of it then fail the early depth test.
void main()
{
}
