// Added only when the user's code declares no global PI (a variable, a
// constant or a #define): upstream's files use PI and usually define it.
const float PI = 3.14159265358979323846;
