// Little helpers to write and read the engine state as raw bytes for checkpoints. The bytes
// are the in-memory representation: a checkpoint resumes bit-identically on the same build
// and is refused (size or tag mismatch) rather than misread on another.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sandpile {

class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof(T));
  }
  template <class T>
  void values(const T* data, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(n);
    append(data, n * sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    values(v.data(), v.size());
  }
  template <class Derived>
  void eigen(const Eigen::DenseBase<Derived>& m) {
    value<std::int64_t>(m.rows());
    values(m.derived().data(), static_cast<std::size_t>(m.size()));
  }
  void tag(std::uint32_t t) { value(t); }
  std::vector<std::byte> take() { return std::move(out_); }

 private:
  void append(const void* p, std::size_t bytes) {
    if (bytes == 0) return;
    const auto at = out_.size();
    out_.resize(at + bytes);
    std::memcpy(out_.data() + at, p, bytes);
  }
  std::vector<std::byte> out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> in) : in_(in) {}

  template <class T>
  T value() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> vector() {
    const auto n = value<std::uint64_t>();
    need(n * sizeof(T));
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), in_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  template <class M>
  void eigen(M& m) {
    const auto rows = value<std::int64_t>();
    const auto data = vector<typename M::Scalar>();
    if (rows <= 0 && !data.empty()) throw std::runtime_error("checkpoint: bad matrix shape");
    if constexpr (M::ColsAtCompileTime == 1) {
      m.resize(static_cast<Eigen::Index>(data.size()));
    } else {
      m.resize(rows, rows > 0 ? static_cast<Eigen::Index>(data.size()) / rows : 0);
    }
    if (!data.empty()) std::memcpy(m.data(), data.data(), data.size() * sizeof(typename M::Scalar));
  }
  void tag(std::uint32_t expected) {
    if (value<std::uint32_t>() != expected)
      throw std::runtime_error("checkpoint: unexpected section (another build or scene?)");
  }
  bool done() const { return pos_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > in_.size()) throw std::runtime_error("checkpoint: truncated state");
  }
  std::span<const std::byte> in_;
  std::size_t pos_ = 0;
};

// One description of a state for both directions: a describe(archive, …) function lists the
// fields once, in order, and runs with a SaveArchive to write a checkpoint and a LoadArchive
// to read it back, so the two cannot drift apart. Fields are passed as lvalues; a SaveArchive
// only reads them.
class SaveArchive {
 public:
  static constexpr bool saving = true;
  explicit SaveArchive(ByteWriter& out) : out_(out) {}
  void tag(std::uint32_t t) { out_.tag(t); }
  // A count the reader checks against its own (`what` names it in the error).
  template <class T>
  void expect(const T& n, const char*) {
    out_.value(n);
  }
  // An object with save(ByteWriter&) const and load(ByteReader&).
  template <class T>
  void object(const T& o) {
    o.save(out_);
  }
  template <class T>
  void value(const T& v) {
    out_.value(v);
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    out_.vector(v);
  }
  template <class T>
  void vectors(const std::vector<std::vector<T>>& vs) {
    out_.value<std::uint64_t>(vs.size());
    for (const auto& v : vs) out_.vector(v);
  }
  template <class M>
  void eigen(const M& m) {
    out_.eigen(m);
  }

 private:
  ByteWriter& out_;
};

class LoadArchive {
 public:
  static constexpr bool saving = false;
  explicit LoadArchive(ByteReader& in) : in_(in) {}
  void tag(std::uint32_t t) { in_.tag(t); }
  template <class T>
  void expect(const T& n, const char* what) {
    if (in_.value<T>() != n) throw std::runtime_error(std::string("checkpoint: ") + what);
  }
  template <class T>
  void object(T& o) {
    o.load(in_);
  }
  template <class T>
  void value(T& v) {
    v = in_.value<T>();
  }
  template <class T>
  void vector(std::vector<T>& v) {
    v = in_.vector<T>();
  }
  template <class T>
  void vectors(std::vector<std::vector<T>>& vs) {
    vs.resize(in_.value<std::uint64_t>());
    for (auto& v : vs) v = in_.vector<T>();
  }
  template <class M>
  void eigen(M& m) {
    in_.eigen(m);
  }

 private:
  ByteReader& in_;
};

}  // namespace sandpile
