#version 330 core
// fiatlux-mutant: term=normal_transform mistake=normal_matrix_missing
in vec3 vPos;
in vec3 vNormal;
out vec4 fragColor;

uniform vec3 ka;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;

uniform vec3 sunDir;
uniform vec3 sunAmbient;
uniform vec3 sunDiffuse;
uniform vec3 sunSpecular;

uniform vec3 lightPos;
uniform vec3 lightAmbient;
uniform vec3 lightDiffuse;
uniform vec3 lightSpecular;
uniform float lightAtten;

layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec3 eye;
};

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 Ld, vec3 Ls)
{
    float NdotL = max(dot(N, L), 0.0);
    vec3 R = reflect(-L, N);
    float RdotV = max(dot(R, V), 0.0);
    return kd * Ld * NdotL + ks * Ls * pow(RdotV, shininess);
}

void main()
{
    vec3 N = normalize(vNormal);
    vec3 V = normalize(eye - vPos);

    vec3 c = ka * sunAmbient + phong(N, normalize(-sunDir), V, sunDiffuse, sunSpecular);

    vec3 toLight = lightPos - vPos;
    float d2 = dot(toLight, toLight);
    vec3 L = normalize(toLight);
    c += ka * lightAmbient + phong(N, L, V, lightDiffuse, lightSpecular) / (lightAtten * d2);

    fragColor = vec4(c, 1.0);
}
