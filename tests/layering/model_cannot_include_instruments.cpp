// Must NOT compile: a target that links only shadelab_model cannot see an instrument header
// (ctest `layering.model_cannot_include_instruments`).
#include "shadelab/scene.h"
#include "shadelab/probe.h"

int main() { return 0; }
