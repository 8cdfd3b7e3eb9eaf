#version 330 core
// fiatlux-correct: incident directions I = normalize(p - light), reflect(I, n), max(dot(-I, n), 0), the spot axis compared with I
// Student J (physics major): thinks in incident directions, the way light travels:
// I points from the light to the surface, so reflect(I, n) directly, and the spot axis is
// compared with I itself.
in vec3 pos_w;
in vec3 nrm_w;
out vec4 out_color;

struct material_t { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct dir_t { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct point_t { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct spot_t { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform material_t material;
uniform dir_t dirLight;
uniform point_t pointLight;
uniform spot_t spotLight;
uniform vec3 eye;

// I: unit direction the light travels at the surface (from the light toward the point).
vec3 lit(vec3 I, vec3 n, vec3 toViewer, vec3 Ld, vec3 Ls)
{
    float cosIn = max(dot(-I, n), 0.0);
    vec3 bounced = reflect(I, n);
    float cosOut = max(dot(bounced, toViewer), 0.0);
    return Ld * material.diffuse * cosIn + Ls * material.specular * pow(cosOut, material.shininess);
}

void main()
{
    vec3 n = normalize(nrm_w);
    vec3 toViewer = normalize(eye - pos_w);
    vec3 c = vec3(0.0);

    if (dirLight.on) {
        vec3 I = normalize(dirLight.dir);
        c += dirLight.ambient * material.ambient + lit(I, n, toViewer, dirLight.diffuse, dirLight.specular);
    }
    if (pointLight.on) {
        vec3 travel = pos_w - pointLight.pos;
        float r2 = dot(travel, travel);
        vec3 I = normalize(travel);
        c += pointLight.ambient * material.ambient;
        c += lit(I, n, toViewer, pointLight.diffuse, pointLight.specular) / (pointLight.attenuation * r2);
    }
    if (spotLight.on) {
        vec3 travel = pos_w - spotLight.pos;
        float r2 = dot(travel, travel);
        vec3 I = normalize(travel);
        float along = dot(I, normalize(spotLight.dir));
        c += spotLight.ambient * material.ambient;
        if (acos(clamp(along, -1.0, 1.0)) <= spotLight.cutoff)
            c += pow(max(along, 0.0), spotLight.exponent)
               * lit(I, n, toViewer, spotLight.diffuse, spotLight.specular) / (spotLight.attenuation * r2);
    }
    out_color = vec4(c, 1.0);
}
