// Broken on purpose: engine/document is the bottom floor and may not include engine/anatomy.
#pragma once
#include "engine/anatomy/spine_spec.h"
