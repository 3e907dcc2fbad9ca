// Moved to common/atomic_file.h; this forwarding header stays only until the planner files being written
// alongside switch their includes, then it goes.
#pragma once
#include "common/atomic_file.h"
