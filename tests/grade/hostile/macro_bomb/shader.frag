#version 330 core
// a macro that doubles 40 times: 2^40 tokens if the preprocessor expands it
#define A0 1.0
#define A1 A0 + A0
#define A2 A1 + A1
#define A3 A2 + A2
#define A4 A3 + A3
#define A5 A4 + A4
#define A6 A5 + A5
#define A7 A6 + A6
#define A8 A7 + A7
#define A9 A8 + A8
#define A10 A9 + A9
#define A11 A10 + A10
#define A12 A11 + A11
#define A13 A12 + A12
#define A14 A13 + A13
#define A15 A14 + A14
#define A16 A15 + A15
#define A17 A16 + A16
#define A18 A17 + A17
#define A19 A18 + A18
#define A20 A19 + A19
#define A21 A20 + A20
#define A22 A21 + A21
#define A23 A22 + A22
#define A24 A23 + A23
#define A25 A24 + A24
#define A26 A25 + A25
#define A27 A26 + A26
#define A28 A27 + A27
#define A29 A28 + A28
#define A30 A29 + A29
#define A31 A30 + A30
#define A32 A31 + A31
#define A33 A32 + A32
#define A34 A33 + A33
#define A35 A34 + A34
#define A36 A35 + A35
#define A37 A36 + A36
#define A38 A37 + A37
#define A39 A38 + A38
#define A40 A39 + A39
// fiatlux reference solution (CSE 167 "Fiat Lux"): fragment stage, Phong lighting per pixel
// with one directional, one point and one spot light.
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

    color = vec4(result, A40);
}
