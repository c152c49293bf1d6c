#include "runscheduler.h"

// The interface has no code of its own; this file keeps one .h/.cpp per class.
