#version 120
// fiatlux-mutant: term=normal_transform mistake=normal_matrix_missing
varying vec3 eyePos;
varying vec3 eyeNormal;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight {
    bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
    vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
};
uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

vec3 lit(vec3 n, vec3 l, vec3 v, vec3 diffuse, vec3 specular)
{
    vec3 r = reflect(-l, n);
    return material.diffuse * diffuse * max(dot(n, l), 0.0) +
           material.specular * specular * pow(max(dot(r, v), 0.0), material.shininess);
}

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 v = normalize(-eyePos);  // the eye sits at the origin of eye space
    vec3 c = vec3(0.0);
    if (dirLight.on)
        c += material.ambient * dirLight.ambient + lit(n, normalize(-dirLight.dir), v, dirLight.diffuse, dirLight.specular);
    if (pointLight.on) {
        vec3 d = pointLight.pos - eyePos;
        float len = length(d);
        c += material.ambient * pointLight.ambient;
        c += lit(n, d / len, v, pointLight.diffuse, pointLight.specular) / (pointLight.attenuation * len * len);
    }
    if (spotLight.on) {
        vec3 d = spotLight.pos - eyePos;
        float len = length(d);
        vec3 l = d / len;
        c += material.ambient * spotLight.ambient;
        float cosine = dot(normalize(spotLight.dir), -l);
        if (acos(clamp(cosine, -1.0, 1.0)) <= spotLight.cutoff)
            c += pow(max(cosine, 0.0), spotLight.exponent) *
                 lit(n, l, v, spotLight.diffuse, spotLight.specular) / (spotLight.attenuation * len * len);
    }
    gl_FragColor = vec4(c, 1.0);
}
