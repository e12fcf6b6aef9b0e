// The camera, the object and the environment lookup every render pass shares
// (docs/brdf-render.md; set by libcommon/render/render_program.cpp).
// Orthographic camera on +Z looking toward -Z, image up +Y, right +X (or with
// IBL_CAMERA_PERSP a pinhole at (0, 0, ibl_uCameraDistance) whose image plane
// through the origin spans ibl_uHalfExtent); the object is the unit sphere at
// the origin; the sphere's tangent frame follows
// CONVENTIONS: X = normalize(cross(+Y, N)), Y = cross(N, X), X = +X near the poles.
// IBL_MESH: the object is a mesh, rasterised first into a G-buffer
// (render/lib/gbuffer.frag) that ibl_shadingPoint reads at this pixel.
uniform ivec2 ibl_uResolution;  // target size in pixels
uniform vec2 ibl_uHalfExtent;   // half-width, half-height of the view in world units
uniform samplerCube ibl_uEnvCube;  // GL_NEAREST: piecewise constant per texel
uniform mat3 ibl_uEnvToWorld;   // R = Rx(theta) Ry(phi): L'(w) = L(R^T w)
// Where this image's pixel (0, 0) lies in the target (0 but for the convolution's level probe,
// which draws parts of one sum side by side, a llvmpipe tile apart, to use every thread).
uniform ivec2 ibl_uPixelOrigin;
#ifdef IBL_CAMERA_PERSP
uniform float ibl_uCameraDistance;
#endif
#ifdef IBL_MESH
uniform sampler2D ibl_uGPosition;  // (position, covered)
uniform sampler2D ibl_uGNormal;    // (normal facing the camera's side, 0)
uniform sampler2D ibl_uGTangent;   // (UV tangent, valid)
#endif

struct ibl_Shading {
  vec3 N, X, Y, V;
};

// This fragment's position in the image, in pixels (gl_FragCoord less the image's origin).
vec2 ibl_fragPixel() {
  return gl_FragCoord.xy - vec2(ibl_uPixelOrigin);
}

// The point of the image plane under this fragment, in world units.
vec2 ibl_imagePoint() {
  return (ibl_fragPixel() / vec2(ibl_uResolution) * 2.0 - 1.0) * ibl_uHalfExtent;
}

// The direction the camera looks along through this fragment (what a background pixel shows).
vec3 ibl_viewRay() {
#ifdef IBL_CAMERA_PERSP
  return normalize(vec3(ibl_imagePoint(), -ibl_uCameraDistance));
#else
  // An orthographic camera alone would show one colour: a pinhole one unit behind the plane.
  return normalize(vec3(ibl_imagePoint(), -1.0));
#endif
}

// CONVENTIONS' sphere rule, also the fallback of meshes without UV tangents.
vec3 ibl_ruleTangent(vec3 N) {
  return abs(N.y) > 0.9999 ? vec3(1.0, 0.0, 0.0) : normalize(cross(vec3(0.0, 1.0, 0.0), N));
}

bool ibl_shadingPoint(out ibl_Shading s) {
  s.V = vec3(0.0, 0.0, 1.0);
  s.N = s.V;
  s.X = vec3(1.0, 0.0, 0.0);
  s.Y = vec3(0.0, 1.0, 0.0);
#ifdef IBL_MESH
  ivec2 px = ivec2(ibl_fragPixel());
  vec4 p = texelFetch(ibl_uGPosition, px, 0);
  if (p.w == 0.0) return false;
#ifdef IBL_CAMERA_PERSP
  s.V = normalize(vec3(0.0, 0.0, ibl_uCameraDistance) - p.xyz);
#endif
  s.N = normalize(texelFetch(ibl_uGNormal, px, 0).xyz);
  // An interpolated normal can face away from the viewer near a silhouette:
  // bend it toward V until N.V = 1e-3 (docs/brdf-render.md, "Meshes").
  float nv = dot(s.N, s.V);
  if (nv < 1e-3) s.N = normalize(s.N + (1e-3 - nv) * s.V);
  vec4 t = texelFetch(ibl_uGTangent, px, 0);
  vec3 x = t.xyz - s.N * dot(s.N, t.xyz);
  s.X = t.w > 0.5 && dot(x, x) > 1e-12 ? normalize(x) : ibl_ruleTangent(s.N);
  s.Y = cross(s.N, s.X);
  return true;
#else
#ifdef IBL_CAMERA_PERSP
  vec3 o = vec3(0.0, 0.0, ibl_uCameraDistance);
  vec3 d = ibl_viewRay();
  float b = dot(o, d);
  float disc = b * b - (dot(o, o) - 1.0);
  if (disc <= 0.0) return false;
  s.N = normalize(o + (-b - sqrt(disc)) * d);
  s.V = -d;
  if (dot(s.N, s.V) <= 0.0) return false;
#else
  vec2 p = ibl_imagePoint();
  float r2 = dot(p, p);
  if (r2 >= 1.0) return false;
  s.N = vec3(p, sqrt(1.0 - r2));
#endif
  s.X = ibl_ruleTangent(s.N);
  s.Y = cross(s.N, s.X);
  return true;
#endif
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
  vec2 p = ibl_fragPixel();
  uint row = uint(ibl_uResolution.y - 1 - int(p.y));
  return row * uint(ibl_uResolution.x) + uint(p.x);
}
