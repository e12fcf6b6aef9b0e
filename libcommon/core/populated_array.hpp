#pragma once
// A fixed-size array of trivially copyable values in populated anonymous memory,
// zero-filled; from 8 MB up on transparent huge pages. For arrays of hundreds of
// MB: on this project's VMs faulting fresh memory in page by page costs ~1.5 s
// per 400 MB, and even populated 4 KB pages ~0.5 s more at their first write;
// 2 MB pages take ~0.1-0.3 s for the same 400 MB.
#include <cstddef>
#include <memory>
#include <span>
#include <type_traits>

namespace ibl {

// Zeroed, populated anonymous memory of `bytes` (> 0), unmapped by the deleter; throws std::bad_alloc.
std::shared_ptr<void> allocatePopulated(std::size_t bytes);

template <class T>
class PopulatedArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  PopulatedArray() = default;
  explicit PopulatedArray(std::size_t n)
      : memory_(n ? allocatePopulated(n * sizeof(T)) : nullptr), data_(static_cast<T*>(memory_.get())), size_(n) {}

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t k) { return data_[k]; }
  const T& operator[](std::size_t k) const { return data_[k]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  operator std::span<const T>() const { return {data_, size_}; }
  // The memory, shared (to hand it to a read-only view without copying).
  const std::shared_ptr<void>& memory() const { return memory_; }

 private:
  std::shared_ptr<void> memory_;
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ibl
