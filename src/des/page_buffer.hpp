#pragma once
// Raw, cache-line aligned storage for the kernel's large arrays: PageBuffer for the side
// heap, AddressReservation for the handler slots. Buffers of 2 MiB or more are 2 MiB
// aligned and advised as transparent huge pages (madvise MADV_HUGEPAGE, where the kernel
// allows it): with a million pending events the queue and slots span hundreds of MB, and
// TLB misses would otherwise cost as much as cache misses. Contents are uninitialised
// (a reservation reads as zero); T must be trivially copyable or constructed by the owner.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace gremlins::des::detail {

class PageBuffer {
 public:
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  PageBuffer() = default;
  explicit PageBuffer(std::size_t bytes) : bytes_(bytes) {
    const std::size_t align = bytes >= kHugePage ? kHugePage : 64;
    const std::size_t rounded = (bytes + align - 1) / align * align;
    data_ = std::aligned_alloc(align, rounded == 0 ? align : rounded);
    if (!data_) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (align == kHugePage) ::madvise(data_, rounded, MADV_HUGEPAGE);
#endif
  }
  PageBuffer(PageBuffer&& o) noexcept : data_(o.data_), bytes_(o.bytes_) {
    o.data_ = nullptr;
    o.bytes_ = 0;
  }
  PageBuffer& operator=(PageBuffer&& o) noexcept {
    if (this != &o) {
      std::free(data_);
      data_ = o.data_;
      bytes_ = o.bytes_;
      o.data_ = nullptr;
      o.bytes_ = 0;
    }
    return *this;
  }
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;
  ~PageBuffer() {
    std::free(data_);
  }

  void* data() const {
    return data_;
  }
  std::size_t size() const {
    return bytes_;
  }

 private:
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
};

// A reservation of address space whose pages are committed only when first touched
// (an anonymous MAP_NORESERVE mapping, advised as huge pages beyond its first 2 MiB):
// an array that can grow to `bytes` without ever moving. If the system refuses the
// whole reservation, successively halved sizes down to `min_bytes` are tried; size()
// tells what was obtained.
class AddressReservation {
 public:
  AddressReservation(std::size_t bytes, std::size_t min_bytes) {
    for (; bytes >= min_bytes; bytes /= 2) {
      void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
      if (p != MAP_FAILED) {
        data_ = p;
        bytes_ = bytes;
#ifdef MADV_HUGEPAGE
        if (bytes > PageBuffer::kHugePage) {
          ::madvise(static_cast<char*>(p) + PageBuffer::kHugePage, bytes - PageBuffer::kHugePage,
                    MADV_HUGEPAGE);
        }
#endif
        return;
      }
    }
    throw std::bad_alloc();
  }
  AddressReservation(const AddressReservation&) = delete;
  AddressReservation& operator=(const AddressReservation&) = delete;
  ~AddressReservation() {
    ::munmap(data_, bytes_);
  }

  void* data() const {
    return data_;
  }
  std::size_t size() const {
    return bytes_;
  }

 private:
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
};

}  // namespace gremlins::des::detail
