#version 410 core
// fiatlux-correct: the camera block with an instance name, every light summed inline
layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec3 eye;
} camera;
uniform vec3 ka, kd, ks;
uniform float shininess;
uniform vec3 sunDir, sunAmbient, sunDiffuse, sunSpecular;
uniform vec3 lightPos, lightAmbient, lightDiffuse, lightSpecular;
uniform float lightAtten;
in vec3 vPos;
in vec3 vNormal;
layout(location = 0) out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(camera.eye - vPos);
    vec3 l = -normalize(sunDir);
    vec3 r = 2.0 * dot(n, l) * n - l;
    vec3 c = ka * sunAmbient + kd * sunDiffuse * max(0.0, dot(n, l))
           + ks * sunSpecular * pow(max(0.0, dot(r, v)), shininess);
    vec3 d = lightPos - vPos;
    l = normalize(d);
    r = 2.0 * dot(n, l) * n - l;
    c += ka * lightAmbient + (kd * lightDiffuse * max(0.0, dot(n, l))
                              + ks * lightSpecular * pow(max(0.0, dot(r, v)), shininess))
                             / (lightAtten * dot(d, d));
    fragColor = vec4(c, 1.0);
}
