// The mesh's G-buffer (read by ibl_shadingPoint in frame.glsl under IBL_MESH):
//   location 0: (world position, 1 = covered)
//   location 1: (unit shading normal facing the side the camera sees, 0)
//   location 2: (interpolated UV tangent, w > 0.5 when it is valid)
// Two-sided: a back face's normal is flipped.
in vec3 ibl_vPosition;
in vec3 ibl_vNormal;
in vec4 ibl_vTangent;
layout(location = 0) out vec4 ibl_outPosition;
layout(location = 1) out vec4 ibl_outNormal;
layout(location = 2) out vec4 ibl_outTangent;
void main() {
  vec3 n = normalize(ibl_vNormal);
  ibl_outPosition = vec4(ibl_vPosition, 1.0);
  ibl_outNormal = vec4(gl_FrontFacing ? n : -n, 0.0);
  ibl_outTangent = ibl_vTangent;
}
