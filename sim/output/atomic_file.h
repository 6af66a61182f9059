#pragma once
// Moved to sim/common/atomic_file.h (a leaf utility). This forwarding header stays only until
// sim/run.cpp includes the new path; then delete it.
#include "sim/common/atomic_file.h"
