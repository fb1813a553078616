// A file that breaks the floors on purpose (tests/layering/check_detects_violations.cmake).
#pragma once
#include "app/main_window.h"
#include "haptics/servo_loop.h"
