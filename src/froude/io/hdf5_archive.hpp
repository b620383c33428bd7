#pragma once
// Flat HDF5 files of named one-dimensional arrays and texts ("group/name" creates the groups),
// with a running checksum over every field in the order written. The checkpoint uses one field
// list for writing and reading (see run/checkpoint.cpp), so both see the same order.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "froude/io/checksum.hpp"

namespace froude::io {

// A file that cannot be read back as written: missing, truncated, corrupted or of another layout.
class ArchiveError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Hdf5Writer {
public:
  // Nothing touches the disk until close(), which writes `path` atomically.
  explicit Hdf5Writer(const std::string& path); // throws OutputError
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  template <class T> void array(const std::string& name, const std::vector<T>& v) { put(name, v.data(), v.size()); }
  template <class T> void scalar(const std::string& name, const T& x) { put(name, &x, 1); }
  void text(const std::string& name, const std::string& s);
  const Checksum& checksum() const { return sum_; }
  void close(); // writes the file; throws OutputError. The destructor discards an unclosed one.

private:
  template <class T> void put(const std::string& name, const T* data, std::size_t n);
  std::string path_;
  std::int64_t file_ = -1;
  Checksum sum_;
};

class Hdf5Reader {
public:
  explicit Hdf5Reader(const std::string& path); // throws ArchiveError
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  template <class T> void array(const std::string& name, std::vector<T>& v) { get(name, v, false); }
  template <class T> void scalar(const std::string& name, T& x) {
    std::vector<T> v;
    get(name, v, true);
    x = v[0];
  }
  void text(const std::string& name, std::string& s);
  const Checksum& checksum() const { return sum_; }

private:
  template <class T> void get(const std::string& name, std::vector<T>& v, bool one);
  std::string path_;
  std::int64_t file_ = -1;
  Checksum sum_;
};

} // namespace froude::io
