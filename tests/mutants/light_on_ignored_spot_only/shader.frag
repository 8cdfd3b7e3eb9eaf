#version 330 core
// fiatlux-mutant: term=on_flags mistake=light_on_ignored
// Student T: added the spot light last, at 3 a.m., and forgot its if (spotLight.on).
in vec3 worldPosition;
in vec3 worldNormal;
out vec4 FragColor;

uniform vec3 eye;
uniform struct Mtl { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;
uniform struct Dir { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;
uniform struct Pnt { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } pointLight;
uniform struct Spt { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                     vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } spotLight;

float diffuseAmount(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
float specularAmount(vec3 n, vec3 l, vec3 v) { return pow(max(dot(reflect(-l, n), v), 0.0), material.shininess); }

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(eye - worldPosition);
    vec3 outc = vec3(0.0);

    if (dirLight.on) {
        vec3 l = normalize(-dirLight.dir);
        outc += material.ambient * dirLight.ambient;
        outc += material.diffuse * dirLight.diffuse * diffuseAmount(n, l);
        outc += material.specular * dirLight.specular * specularAmount(n, l, v);
    }

    if (pointLight.on) {
        vec3 l = normalize(pointLight.pos - worldPosition);
        float d = length(pointLight.pos - worldPosition);
        float a = 1.0 / (pointLight.attenuation * d * d);
        outc += material.ambient * pointLight.ambient;
        outc += a * material.diffuse * pointLight.diffuse * diffuseAmount(n, l);
        outc += a * material.specular * pointLight.specular * specularAmount(n, l, v);
    }

    // spot light
    {
        vec3 l = normalize(spotLight.pos - worldPosition);
        float d = length(spotLight.pos - worldPosition);
        float cosine = dot(normalize(spotLight.dir), -l);
        outc += material.ambient * spotLight.ambient;
        if (acos(clamp(cosine, -1.0, 1.0)) <= spotLight.cutoff) {
            float a = pow(max(cosine, 0.0), spotLight.exponent) / (spotLight.attenuation * d * d);
            outc += a * material.diffuse * spotLight.diffuse * diffuseAmount(n, l);
            outc += a * material.specular * spotLight.specular * specularAmount(n, l, v);
        }
    }

    FragColor = vec4(outc, 1.0);
}
