// The clip box's faces, for the entry and exit points of the rays (Voreen's entry/exit points).
layout(location = 0) in vec3 aPosition;  // world space
uniform mat4 uViewProjection;
out vec3 vWorld;

void main()
{
    vWorld = aPosition;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
