// The camera, the object and the environment lookup every render pass shares
// (docs/brdf-render.md; set by libcommon/render/render_program.cpp).
// Orthographic camera on +Z looking toward -Z, image up +Y, right +X; the
// object is the unit sphere at the origin; the sphere's tangent frame follows
// CONVENTIONS: X = normalize(cross(+Y, N)), Y = cross(N, X), X = +X near the poles.
uniform ivec2 ibl_uResolution;  // target size in pixels
uniform vec2 ibl_uHalfExtent;   // half-width, half-height of the view in world units
uniform samplerCube ibl_uEnvCube;  // GL_NEAREST: piecewise constant per texel
uniform mat3 ibl_uEnvToWorld;   // R = Rx(theta) Ry(phi): L'(w) = L(R^T w)

struct ibl_Shading {
  vec3 N, X, Y, V;
};

// The point of the image plane under this fragment, in world units.
vec2 ibl_imagePoint() {
  return (gl_FragCoord.xy / vec2(ibl_uResolution) * 2.0 - 1.0) * ibl_uHalfExtent;
}

bool ibl_shadingPoint(out ibl_Shading s) {
  vec2 p = ibl_imagePoint();
  float r2 = dot(p, p);
  s.V = vec3(0.0, 0.0, 1.0);
  if (r2 >= 1.0) {
    s.N = s.V;
    s.X = vec3(1.0, 0.0, 0.0);
    s.Y = vec3(0.0, 1.0, 0.0);
    return false;
  }
  s.N = vec3(p, sqrt(1.0 - r2));
  s.X = abs(s.N.y) > 0.9999 ? vec3(1.0, 0.0, 0.0) : normalize(cross(vec3(0.0, 1.0, 0.0), s.N));
  s.Y = cross(s.N, s.X);
  return true;
}

// Radiance of the rotated environment toward world direction w, and the
// unrotated map's direction for it.
vec3 ibl_worldToMap(vec3 w) {
  return transpose(ibl_uEnvToWorld) * w;
}
vec3 ibl_mapRadiance(vec3 mapDirection) {
  return textureLod(ibl_uEnvCube, mapDirection, 0.0).rgb;
}
vec3 ibl_worldRadiance(vec3 w) {
  return ibl_mapRadiance(ibl_worldToMap(w));
}

// Row 0 at the top, as the readback and every file: the pixel index of the RNG key.
uint ibl_pixelIndex() {
  uint row = uint(ibl_uResolution.y - 1 - int(gl_FragCoord.y));
  return row * uint(ibl_uResolution.x) + uint(gl_FragCoord.x);
}
