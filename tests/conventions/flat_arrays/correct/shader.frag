#version 330 core
// fiatlux-correct: parallel arrays of plain uniforms, one colour per light, a loop to the count
in vec3 worldPos;
in vec3 worldNormal;
out vec4 color;

uniform vec3 ka;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;
uniform vec3 camPos;
uniform vec3 ambientColor;

uniform vec3 lightPositions[4];
uniform vec3 lightColors[4];
uniform float lightAttenuations[4];
uniform int numLights;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(camPos - worldPos);
    vec3 result = ka * ambientColor;
    for (int i = 0; i < numLights; i++) {
        vec3 toLight = lightPositions[i] - worldPos;
        float d2 = dot(toLight, toLight);
        vec3 l = normalize(toLight);
        vec3 r = reflect(-l, n);
        vec3 diffuse = kd * lightColors[i] * max(dot(n, l), 0.0);
        vec3 specular = ks * lightColors[i] * pow(max(dot(r, v), 0.0), shininess);
        result += (diffuse + specular) / (lightAttenuations[i] * d2);
    }
    color = vec4(result, 1.0);
}
