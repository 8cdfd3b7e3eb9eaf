#version 460 core
// fiatlux-correct: GLSL 4.60, varyings matched by location, the eye from inverse(view), lit relative to the eye, variant=specular_gated_by_ndotl
layout(location = 0) in vec3 surfacePos;
layout(location = 1) in vec3 surfaceNormal;

uniform mat4 view;

uniform struct { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;
uniform struct { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;
uniform struct { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } pointLight;
uniform struct {
    bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
    vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
} spotLight;

layout(location = 0) out vec4 fragColor;

// Positions are taken relative to the camera first: p is the surface as seen from the eye.
vec3 shade(vec3 n, vec3 l, vec3 v, vec3 Ld, vec3 Ls)
{
    float ndl = dot(n, l);
    vec3 d = material.diffuse * Ld * max(ndl, 0.0);
    vec3 s = vec3(0.0);
    if (ndl > 0.0) {
        vec3 r = reflect(-l, n);
        s = material.specular * Ls * pow(max(dot(r, v), 0.0), material.shininess);
    }
    return d + s;
}

void main()
{
    vec3 eyePos = inverse(view)[3].xyz;
    vec3 p = surfacePos - eyePos;          // eye-relative surface position
    vec3 n = normalize(surfaceNormal);
    vec3 v = normalize(-p);
    vec3 total = vec3(0.0);

    if (dirLight.on) {
        vec3 l = -normalize(dirLight.dir);
        total += material.ambient * dirLight.ambient + shade(n, l, v, dirLight.diffuse, dirLight.specular);
    }
    if (pointLight.on) {
        vec3 q = pointLight.pos - eyePos;  // the light, eye-relative
        vec3 toL = q - p;
        float dd = dot(toL, toL);
        vec3 l = toL * inversesqrt(dd);
        total += material.ambient * pointLight.ambient;
        total += shade(n, l, v, pointLight.diffuse, pointLight.specular) * (1.0 / (pointLight.attenuation * dd));
    }
    if (spotLight.on) {
        vec3 q = spotLight.pos - eyePos;
        vec3 toL = q - p;
        float dd = dot(toL, toL);
        vec3 l = toL * inversesqrt(dd);
        float c = dot(-l, normalize(spotLight.dir));
        total += material.ambient * spotLight.ambient;
        if (c >= cos(spotLight.cutoff)) {
            float k = pow(max(c, 0.0), spotLight.exponent) / (spotLight.attenuation * dd);
            total += k * shade(n, l, v, spotLight.diffuse, spotLight.specular);
        }
    }
    fragColor = vec4(total, 1.0);
}
