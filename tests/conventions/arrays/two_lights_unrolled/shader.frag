#version 330 core
// fiatlux-mutant: term=elements mistake=unexplained likely=first_elements
// The point lights written out one by one: the third element (pointLights[2]) was never added.
in vec3 fragPos;
in vec3 fragNormal;
out vec4 color;

uniform vec3 eye;
uniform struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;
uniform struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;
uniform struct PointLight {
    bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
} pointLights[3];
uniform int numPointLights;
uniform struct SpotLight {
    bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
    vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
} spotLight;

vec3 shadePoint(PointLight L, vec3 N, vec3 V)
{
    if (!L.on) return vec3(0.0);
    vec3 toL = L.pos - fragPos;
    float dist2 = dot(toL, toL);
    vec3 Ldir = normalize(toL);
    vec3 R = reflect(-Ldir, N);
    vec3 lit = material.diffuse * L.diffuse * max(dot(N, Ldir), 0.0)
             + material.specular * L.specular * pow(max(dot(R, V), 0.0), material.shininess);
    return material.ambient * L.ambient + lit / (L.attenuation * dist2);
}

void main()
{
    vec3 N = normalize(fragNormal);
    vec3 V = normalize(eye - fragPos);
    vec3 c = vec3(0.0);
    if (dirLight.on) {
        vec3 Ldir = normalize(-dirLight.dir);
        vec3 R = reflect(-Ldir, N);
        c += material.ambient * dirLight.ambient
           + material.diffuse * dirLight.diffuse * max(dot(N, Ldir), 0.0)
           + material.specular * dirLight.specular * pow(max(dot(R, V), 0.0), material.shininess);
    }
    if (numPointLights > 0) c += shadePoint(pointLights[0], N, V);
    if (numPointLights > 1) c += shadePoint(pointLights[1], N, V);
    if (spotLight.on) {
        vec3 toL = spotLight.pos - fragPos;
        float d = length(toL);
        vec3 Ldir = toL / d;
        c += material.ambient * spotLight.ambient;
        float cosA = dot(normalize(spotLight.dir), -Ldir);
        if (acos(clamp(cosA, -1.0, 1.0)) <= spotLight.cutoff) {
            vec3 R = reflect(-Ldir, N);
            vec3 lit = material.diffuse * spotLight.diffuse * max(dot(N, Ldir), 0.0)
                     + material.specular * spotLight.specular * pow(max(dot(R, V), 0.0), material.shininess);
            c += pow(max(cosA, 0.0), spotLight.exponent) * lit / (spotLight.attenuation * d * d);
        }
    }
    color = vec4(c, 1.0);
}
