#pragma once
// Counts heap allocations made by the current thread, to assert that real-time code
// (controller step, FK, Jacobian, IK) allocates nothing. Linked into every test executable:
// it replaces the global operator new/delete with counting versions.
#include <cstddef>

namespace bodyfollow::testing {

// Allocations by this thread since the program started.
[[nodiscard]] std::size_t allocation_count();

// Counts allocations made by this thread inside its scope.
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace bodyfollow::testing
