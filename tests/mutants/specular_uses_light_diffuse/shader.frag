#version 330 core
// fiatlux-mutant: term=specular mistake=unexplained likely=specular_uses_light_diffuse
// Student O: a "light colour" helper that returns the light's diffuse colour, reused for the highlight.
in VertexOut { vec3 pos; vec3 nrm; } fi;
out vec4 FragColor;

uniform vec3 eye;
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

// Everything except the ambient, for a light of colour lightColor arriving along l.
vec3 direct(vec3 n, vec3 l, vec3 v, vec3 lightColor)
{
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(reflect(-l, n), v), 0.0), material.shininess);
    return lightColor * (material.diffuse * diff + material.specular * spec);
}

void main()
{
    vec3 n = normalize(fi.nrm);
    vec3 v = normalize(eye - fi.pos);
    vec3 c = vec3(0.0);
    if (dirLight.on)
        c += material.ambient * dirLight.ambient + direct(n, normalize(-dirLight.dir), v, dirLight.diffuse);
    if (pointLight.on) {
        vec3 d = pointLight.pos - fi.pos;
        float dist = length(d);
        c += material.ambient * pointLight.ambient;
        c += direct(n, d / dist, v, pointLight.diffuse) / (pointLight.attenuation * dist * dist);
    }
    if (spotLight.on) {
        vec3 d = spotLight.pos - fi.pos;
        float dist = length(d);
        vec3 l = d / dist;
        float t = dot(normalize(spotLight.dir), -l);
        c += material.ambient * spotLight.ambient;
        if (acos(clamp(t, -1.0, 1.0)) <= spotLight.cutoff)
            c += pow(max(t, 0.0), spotLight.exponent) * direct(n, l, v, spotLight.diffuse)
                 / (spotLight.attenuation * dist * dist);
    }
    FragColor = vec4(c, 1.0);
}
