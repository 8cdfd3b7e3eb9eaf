#version 330 core
// fiatlux-correct: the vec4s used whole (w = 0 for directions), bool(int) flags, the coefficients dotted with (1, d, d*d)
struct Material { vec4 ambient; vec4 diffuse; vec4 specular; int shininess; };
struct Sun { int enabled; vec4 direction; vec4 ambient; vec4 diffuse; vec4 specular; };
struct Lamp { int enabled; vec4 position; vec4 ambient; vec4 diffuse; vec4 specular; vec3 attenuation; };
struct Spot { int enabled; vec4 position; vec4 direction; float cosCutoff; int exponent;
              vec4 ambient; vec4 diffuse; vec4 specular; vec3 attenuation; };

uniform Material uMaterial;
uniform Sun uSun;
uniform Lamp uLamp;
uniform Spot uSpot;
uniform vec4 uCameraPos;

in vec4 vPosition;
in vec3 vNormal;
out vec4 fragColor;

void main() {
    vec4 N = vec4(normalize(vNormal), 0.0);
    vec4 V = normalize(uCameraPos - vPosition);
    vec4 sum = vec4(0.0);

    if (bool(uSun.enabled)) {
        vec4 L = -normalize(uSun.direction);
        vec4 R = 2.0 * dot(N, L) * N - L;
        sum += uMaterial.ambient * uSun.ambient
             + uMaterial.diffuse * uSun.diffuse * max(0.0, dot(N, L))
             + uMaterial.specular * uSun.specular * pow(max(0.0, dot(R, V)), float(uMaterial.shininess));
    }
    if (bool(uLamp.enabled)) {
        vec4 D = uLamp.position - vPosition;
        float d = length(D);
        vec4 L = D / d;
        vec4 R = 2.0 * dot(N, L) * N - L;
        float att = 1.0 / dot(uLamp.attenuation, vec3(1.0, d, d * d));
        sum += uMaterial.ambient * uLamp.ambient
             + att * (uMaterial.diffuse * uLamp.diffuse * max(0.0, dot(N, L))
                      + uMaterial.specular * uLamp.specular * pow(max(0.0, dot(R, V)), float(uMaterial.shininess)));
    }
    if (bool(uSpot.enabled)) {
        vec4 D = uSpot.position - vPosition;
        float d = length(D);
        vec4 L = D / d;
        vec4 R = 2.0 * dot(N, L) * N - L;
        float cosAngle = dot(normalize(uSpot.direction), -L);
        float cone = cosAngle < uSpot.cosCutoff ? 0.0 : pow(cosAngle, float(uSpot.exponent));
        float att = 1.0 / dot(uSpot.attenuation, vec3(1.0, d, d * d));
        sum += uMaterial.ambient * uSpot.ambient
             + cone * att * (uMaterial.diffuse * uSpot.diffuse * max(0.0, dot(N, L))
                             + uMaterial.specular * uSpot.specular * pow(max(0.0, dot(R, V)), float(uMaterial.shininess)));
    }
    fragColor = vec4(sum.rgb, 1.0);
}
