// A WebGL 2 course's module: both shaders in template literals, compiled by the page's script.
// fiatlux check --extract js reads them in place.
import { createProgram } from "./gl-util.js";

const greeting = 'not a shader: "#version" in a quoted string is skipped';

export const vertexSource = `#version 300 es
// A WebGL 2 student's vertex stage: GLSL ES 3.00, the normal by inverse(transpose).
// Passes the world-space position and normal to the fragment stage, which lights per pixel.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 fragPos;     // world space
out vec3 fragNormal;  // world space, not yet renormalised

void main()
{
    vec4 world = model * vec4(position, 1.0);
    fragPos = world.xyz;
    // Normals transform by the inverse transpose, so non-uniform scale keeps them perpendicular.
    fragNormal = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * world;
}
`;

/* the fragment stage: Phong lighting per pixel */
export const fragmentSource = `#version 300 es
precision highp float;
in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 eye;

uniform struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
} material;

uniform struct DirLight {
    bool on;
    vec3 dir;        // the direction the light travels
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
} dirLight;

uniform struct PointLight {
    bool on;
    vec3 pos;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
} pointLight;

uniform struct SpotLight {
    bool on;
    vec3 pos;
    vec3 dir;        // the cone's axis, away from the light
    float cutoff;    // half-angle, radians
    float exponent;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
} spotLight;

out vec4 color;

// k_d L_d max(0, n.l) + k_s L_s max(0, r.v)^alpha, with r = reflect(-l, n)
vec3 diffuseSpecular(vec3 n, vec3 l, vec3 v, vec3 Ld, vec3 Ls)
{
    vec3 r = reflect(-l, n);
    vec3 diffuse = material.diffuse * Ld * max(0.0, dot(n, l));
    vec3 specular = material.specular * Ls * pow(max(0.0, dot(r, v)), material.shininess);
    return diffuse + specular;
}

void main()
{
    vec3 n = normalize(fragNormal);
    vec3 v = normalize(eye - fragPos);
    vec3 result = vec3(0.0);

    if (dirLight.on) {
        vec3 l = normalize(-dirLight.dir);
        result += material.ambient * dirLight.ambient;
        result += diffuseSpecular(n, l, v, dirLight.diffuse, dirLight.specular);
    }

    if (pointLight.on) {
        vec3 toLight = pointLight.pos - fragPos;
        float d = length(toLight);
        vec3 l = toLight / d;
        result += material.ambient * pointLight.ambient;
        result += diffuseSpecular(n, l, v, pointLight.diffuse, pointLight.specular)
                  / (pointLight.attenuation * d * d);
    }

    if (spotLight.on) {
        vec3 toLight = spotLight.pos - fragPos;
        float d = length(toLight);
        vec3 l = toLight / d;
        result += material.ambient * spotLight.ambient;
        float cosAngle = dot(normalize(spotLight.dir), -l);
        if (acos(clamp(cosAngle, -1.0, 1.0)) <= spotLight.cutoff) {
            float spot = pow(max(cosAngle, 0.0), spotLight.exponent);
            result += spot * diffuseSpecular(n, l, v, spotLight.diffuse, spotLight.specular)
                      / (spotLight.attenuation * d * d);
        }
    }

    color = vec4(result, 1.0);
}
`;

export function makeLitProgram(gl) {
  return createProgram(gl, vertexSource, fragmentSource);
}
