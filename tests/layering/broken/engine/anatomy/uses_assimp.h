// A file that breaks the floors on purpose (tests/layering/check_detects_violations.cmake).
#pragma once
#include <assimp/scene.h>
