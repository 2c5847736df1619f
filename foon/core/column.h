#pragma once
/// Column<T>: one flat array of a compact FOON, either owned (built in memory) or a view
/// into a pack file mapped into memory (see pack.h). Reading never copies a view; the
/// first change to a viewed column copies it into memory (a FOON loaded from a pack and
/// then added to, say).

#include <cstddef>
#include <span>
#include <vector>

#include "foon/util/huge_allocator.h"

namespace foon {

template <class T>
class Column {
 public:
  std::size_t size() const { return viewing_ ? view_size_ : owned_.size(); }
  bool empty() const { return size() == 0; }
  const T* data() const { return viewing_ ? view_ : owned_.data(); }
  const T& operator[](std::size_t i) const { return data()[i]; }
  const T& back() const { return data()[size() - 1]; }
  std::span<const T> span() const { return {data(), size()}; }
  std::span<const T> span(std::size_t begin, std::size_t count) const { return {data() + begin, count}; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size(); }

  /// The owned vector, to change (a viewed column is copied first).
  Array<T>& mutate() {
    if (viewing_) {
      owned_.assign(view_, view_ + view_size_);
      viewing_ = false;
      view_ = nullptr;
      view_size_ = 0;
    }
    return owned_;
  }
  void push_back(const T& value) { mutate().push_back(value); }
  void clear() {
    owned_.clear();
    viewing_ = false;
    view_ = nullptr;
    view_size_ = 0;
  }
  /// Gives back the room a vector filled by push_back keeps beyond its size.
  void shrink() {
    if (!viewing_) owned_.shrink_to_fit();
  }
  /// Makes the column a view of size elements at data, which must outlive it.
  void view(const T* data, std::size_t size) {
    owned_ = {};
    viewing_ = true;
    view_ = data;
    view_size_ = size;
  }
  /// Bytes held in memory (a view holds none), counting the room kept for growth or not.
  std::size_t owned_bytes() const { return owned_.capacity() * sizeof(T); }
  std::size_t used_bytes() const { return viewing_ ? 0 : owned_.size() * sizeof(T); }

 private:
  Array<T> owned_;
  bool viewing_ = false;
  const T* view_ = nullptr;
  std::size_t view_size_ = 0;
};

}  // namespace foon
