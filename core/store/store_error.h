#pragma once

#include <stdexcept>

namespace acrl::store {

/// A database that cannot be opened, read or written; the message names the file and the cause.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A study database that another process holds for writing; the message names that process
/// (program, PID, host, since when). It can still be opened read-only, for review.
class DatabaseInUseError : public StoreError {
 public:
  using StoreError::StoreError;
};

/// A study database that cannot be written here (a read-only file, folder or medium), opened
/// where writing is needed. It can still be opened read-only, for review.
class ReadOnlyStoreError : public StoreError {
 public:
  using StoreError::StoreError;
};

}  // namespace acrl::store
