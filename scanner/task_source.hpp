// Task sources: what to scan next (views, frontier points, the known scene). Interface defined by
// the mapping issue; the registry exists now so that configs can name back-ends.
#pragma once

namespace omtscan {
class TaskSource;
}  // namespace omtscan
