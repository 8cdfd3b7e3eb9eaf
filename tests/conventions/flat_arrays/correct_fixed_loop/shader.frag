#version 330 core
// fiatlux-correct: a loop to the arrays' size that stops at the count, a helper per light
#define MAX_LIGHTS 4
in vec3 worldPos;
in vec3 worldNormal;
layout(location = 0) out vec4 color;

uniform vec3 ka, kd, ks;
uniform float shininess;
uniform vec3 camPos;
uniform vec3 ambientColor;
uniform vec3 lightPositions[MAX_LIGHTS];
uniform vec3 lightColors[MAX_LIGHTS];
uniform float lightAttenuations[MAX_LIGHTS];
uniform int numLights;

vec3 shade(int i, vec3 n, vec3 v) {
    vec3 L = lightPositions[i] - worldPos;
    float dist = length(L);
    L /= dist;
    float ndotl = max(0.0, dot(n, L));
    vec3 R = reflect(-L, n);
    float rdotv = max(0.0, dot(R, v));
    float falloff = 1.0 / (lightAttenuations[i] * dist * dist);
    return falloff * lightColors[i] * (kd * ndotl + ks * pow(rdotv, shininess));
}

void main() {
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(camPos - worldPos);
    vec3 c = ka * ambientColor;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= numLights) break;
        c += shade(i, n, v);
    }
    color = vec4(c, 1.0);
}
