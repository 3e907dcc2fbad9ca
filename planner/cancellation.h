// Moved to common/cancellation.h; this forwarding header stays only until the planner files being written
// alongside switch their includes, then it goes.
#pragma once
#include "common/cancellation.h"
