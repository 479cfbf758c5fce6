// StateHasher is header-only; this unit keeps the one-concept-per-file layout and the build list explicit.
#include "sim/state_hash.h"
