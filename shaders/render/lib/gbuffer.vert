// The mesh's G-buffer pass (libcommon/render/mesh_gbuffer.cpp): world-space
// mesh vertices (already in the unit sphere's frame) through brdf-render's
// camera. Ortho: the image plane spans ibl_uHalfExtent, depth -z/2. Persp
// (IBL_CAMERA_PERSP): a pinhole at (0, 0, d) whose plane through the origin
// spans ibl_uHalfExtent, depth between ibl_uDepthRange (near, far) along -Z.
// No #version: the program starts with the camera's #define.
layout(location = 0) in vec3 ibl_inPosition;
layout(location = 1) in vec3 ibl_inNormal;
layout(location = 2) in vec4 ibl_inTangent;
uniform vec2 ibl_uHalfExtent;
#ifdef IBL_CAMERA_PERSP
uniform float ibl_uCameraDistance;
uniform vec2 ibl_uDepthRange;
#endif
out vec3 ibl_vPosition;
out vec3 ibl_vNormal;
out vec4 ibl_vTangent;
void main() {
  ibl_vPosition = ibl_inPosition;
  ibl_vNormal = ibl_inNormal;
  ibl_vTangent = ibl_inTangent;
#ifdef IBL_CAMERA_PERSP
  float d = ibl_uCameraDistance, n = ibl_uDepthRange.x, f = ibl_uDepthRange.y;
  float e = d - ibl_inPosition.z;  // distance in front of the camera
  gl_Position = vec4(ibl_inPosition.xy * d / ibl_uHalfExtent, ((f + n) * e - 2.0 * f * n) / (f - n), e);
#else
  gl_Position = vec4(ibl_inPosition.xy / ibl_uHalfExtent, -0.5 * ibl_inPosition.z, 1.0);
#endif
}
