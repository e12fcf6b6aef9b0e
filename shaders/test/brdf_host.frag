#version 410 core
// Host for text added from memory (a stand-in for a user's BRDF chunk).
out vec4 fragColour;
