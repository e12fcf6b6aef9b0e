#version 410 core
// First chunk of every shader that hosts a user's BRDF (libcommon/brdf/assembly).
// Everything declared here is prefixed ibl_: users' .brdf files define their
// own PI, sqr and friends at global scope, and must never collide with ours.
const float ibl_PI = 3.14159265358979323846;

// An orthonormal basis around unit n (Duff et al. 2017, "Building an orthonormal basis, revisited").
void ibl_basis(vec3 n, out vec3 t, out vec3 b) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}
