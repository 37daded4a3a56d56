#pragma once
// Move-only type-erased `void()` callable with fixed inline storage and no heap
// allocation. Callables whose captures exceed kHandlerCapacity bytes are rejected at
// compile time: capture a pointer to the model's state instead. The kernel stores
// handlers in its own slots (see simulator.hpp); Handler is the form in which a handler
// can be held or passed around by models before it is scheduled.

#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace gremlins::des {

inline constexpr std::size_t kHandlerCapacity = 48;
// Captures may hold pointers, integers and doubles; 8-byte alignment lets a kernel slot
// (storage, ops pointer, generation, free-list link) fill exactly one 64-byte line.
inline constexpr std::size_t kHandlerAlignment = 8;

namespace detail {

struct HandlerOps {
  void (*invoke)(void* self);
  // Move-constructs *src into dst and destroys *src.
  void (*relocate)(void* dst, void* src);
  // nullptr when the callable is trivially destructible.
  void (*destroy)(void* self);
};

template <class F>
inline constexpr HandlerOps kOpsFor{
    [](void* self) { (*static_cast<F*>(self))(); },
    [](void* dst, void* src) {
      F* s = static_cast<F*>(src);
      ::new (dst) F(std::move(*s));
      s->~F();
    },
    std::is_trivially_destructible_v<F> ? nullptr
                                        : +[](void* self) { static_cast<F*>(self)->~F(); },
};

template <class F>
constexpr void check_storable() {
  static_assert(sizeof(F) <= kHandlerCapacity,
                "event handler captures too much state: capture a pointer instead");
  static_assert(alignof(F) <= kHandlerAlignment, "event handler captures over-aligned state");
  static_assert(std::is_nothrow_move_constructible_v<F>,
                "event handler must be nothrow move constructible");
}

// Raw storage plus ops pointer; the common part of Handler and kernel slots.
struct HandlerStorage {
  alignas(kHandlerAlignment) unsigned char bytes[kHandlerCapacity];
  const HandlerOps* ops = nullptr;

  template <class F>
  void emplace(F&& f) {
    using D = std::decay_t<F>;
    check_storable<D>();
    ::new (static_cast<void*>(bytes)) D(std::forward<F>(f));
    ops = &kOpsFor<D>;
  }
  void relocate_from(HandlerStorage& other) {
    ops = other.ops;
    if (ops) ops->relocate(bytes, other.bytes);
    other.ops = nullptr;
  }
  void reset() {
    if (ops && ops->destroy) ops->destroy(bytes);
    ops = nullptr;
  }
};

}  // namespace detail

class Handler {
 public:
  Handler() = default;
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, Handler> &&
                                              std::is_invocable_r_v<void, F&>>>
  Handler(F&& f) {  // NOLINT(google-explicit-constructor): lambdas convert implicitly
    storage_.emplace(std::forward<F>(f));
  }
  Handler(Handler&& o) noexcept { storage_.relocate_from(o.storage_); }
  Handler& operator=(Handler&& o) noexcept {
    if (this != &o) {
      storage_.reset();
      storage_.relocate_from(o.storage_);
    }
    return *this;
  }
  Handler(const Handler&) = delete;
  Handler& operator=(const Handler&) = delete;
  ~Handler() { storage_.reset(); }

  explicit operator bool() const { return storage_.ops != nullptr; }
  void operator()() { storage_.ops->invoke(storage_.bytes); }

 private:
  friend class Simulator;
  detail::HandlerStorage storage_;
};

}  // namespace gremlins::des
