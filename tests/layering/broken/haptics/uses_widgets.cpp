// A file that breaks the floors on purpose (tests/layering/check_detects_violations.cmake).
#include "engine/fe/fe_model.h"
#include "widgets/spine_view.h"
