// Writes the world position of the face: front faces give the entry points, back faces the exits.
in vec3 vWorld;
out vec4 fragColor;

void main()
{
    fragColor = vec4(vWorld, 1.0);
}
