#version 330 core
// Student G (learned from a tangent-space tutorial): the vectors to the eye and to the lights are
// computed per vertex, left unnormalised, and interpolated; the fragment stage normalises them.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 eye;

struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform PointLight pointLight;
uniform SpotLight spotLight;

out vec3 toEye;     // eye - p, world space, not normalised
out vec3 toPoint;   // pointLight.pos - p
out vec3 toSpot;    // spotLight.pos - p
out vec3 nWorld;

void main()
{
    vec3 p = (model * vec4(position, 1.0)).xyz;
    toEye = eye - p;
    toPoint = pointLight.pos - p;
    toSpot = spotLight.pos - p;
    nWorld = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * vec4(p, 1.0);
}
