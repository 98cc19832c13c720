#pragma once

#include <stdexcept>

namespace acrl::store {

/// A database that cannot be opened, read or written; the message names the file and the cause.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace acrl::store
