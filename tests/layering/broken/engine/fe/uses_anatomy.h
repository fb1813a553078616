// A file that breaks the floors on purpose (tests/layering/check_detects_violations.cmake).
#pragma once
#include "engine/anatomy/level.h"
#include <QWidget>
