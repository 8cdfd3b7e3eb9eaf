// The spec's "host": {"uniform_setters": [..., "uploadVec3"]} makes uploadVec3 a lookup
// (specs/arrays.json); setColor is not in that list, so it is not.
void Sky::bind(Uploader& up)
{
    up.uploadVec3("spotLight.direction", dir);
    up.setColor("notAUniform", c);
}
