// A valid helper; included twice by test/error_after_include.frag to show
// that a file is only pasted once.
vec4 goodColour() { return vec4(0.25, 0.5, 0.75, 1.0); }
