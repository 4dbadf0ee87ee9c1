#pragma once
// ParticleStore<dim>: particles as structure of arrays, one std::vector per field.
//
// Every store has Position, ParticleKind, Body and Id; other fields are added by the stages that
// need them (add<Tag>()). Particles [0, local_count()) are this process's own; particles
// [local_count(), size()) are the halo, copies of neighbours owned elsewhere (empty in a
// single-process run). Neighbour searches query local + halo, stages write local only.
#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/fields.hpp"

namespace ryushi {

/// Element type of a field, for I/O.
enum class ScalarType { float64, int64, int32, uint8 };

/// Bytes of one scalar of `t`.
constexpr std::size_t scalar_bytes(ScalarType t) {
  return t == ScalarType::uint8 ? 1 : t == ScalarType::int32 ? 4 : 8;
}

/// Type-erased view of one field: what I/O and reordering need.
class FieldArray {
 public:
  virtual ~FieldArray() = default;
  virtual std::string_view label() const = 0;
  virtual ScalarType scalar_type() const = 0;
  /// Number of scalar components per particle (1, 2 or 3).
  virtual int components() const = 0;
  /// Raw contiguous data: components() scalars of scalar_type() per particle.
  virtual const void* data() const = 0;
  virtual void* mutable_data() = 0;
  virtual void resize(std::size_t n) = 0;
  /// new[i] = old[order[i]] for i < order.size(); the field's size becomes order.size().
  virtual void gather(std::span<const Index> order) = 0;
  /// Copy particle `from` of `src` (same field type) to particle `to` of this field.
  virtual void copy_particle(const FieldArray& src, Index from, Index to) = 0;
  virtual std::unique_ptr<FieldArray> empty_clone() const = 0;
  virtual std::type_index tag() const = 0;
};

/// One field's local particles as bytes (checkpoints: ParticleStore::raw_fields, restore_raw).
struct RawField {
  std::string label;
  ScalarType type = ScalarType::float64;
  int components = 1;
  std::vector<unsigned char> bytes;  ///< local particles * components * scalar_bytes(type)
};

namespace detail {
template <class T>
struct ScalarInfo;
template <> struct ScalarInfo<Real> { static constexpr ScalarType type = ScalarType::float64; static constexpr int n = 1; };
template <> struct ScalarInfo<std::int64_t> { static constexpr ScalarType type = ScalarType::int64; static constexpr int n = 1; };
template <> struct ScalarInfo<std::int32_t> { static constexpr ScalarType type = ScalarType::int32; static constexpr int n = 1; };
template <> struct ScalarInfo<std::uint8_t> { static constexpr ScalarType type = ScalarType::uint8; static constexpr int n = 1; };
template <> struct ScalarInfo<Kind> { static constexpr ScalarType type = ScalarType::uint8; static constexpr int n = 1; };
template <int d> struct ScalarInfo<Vec<d>> { static constexpr ScalarType type = ScalarType::float64; static constexpr int n = d; };

template <class Tag, class T>
class TypedFieldArray final : public FieldArray {
 public:
  std::vector<T> values;
  std::string_view label() const override { return Tag::label; }
  ScalarType scalar_type() const override { return ScalarInfo<T>::type; }
  int components() const override { return ScalarInfo<T>::n; }
  const void* data() const override { return values.data(); }
  void* mutable_data() override { return values.data(); }
  void resize(std::size_t n) override { values.resize(n, zero()); }
  void gather(std::span<const Index> order) override {
    std::vector<T> out(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = values[static_cast<std::size_t>(order[i])];
    values.swap(out);
  }
  void copy_particle(const FieldArray& src, Index from, Index to) override {
    values[static_cast<std::size_t>(to)] =
        static_cast<const TypedFieldArray&>(src).values[static_cast<std::size_t>(from)];
  }
  std::unique_ptr<FieldArray> empty_clone() const override {
    return std::make_unique<TypedFieldArray>();
  }
  std::type_index tag() const override { return typeid(Tag); }
  static T zero() {
    if constexpr (std::is_same_v<T, Kind>) return Kind::fluid;
    else if constexpr (std::is_arithmetic_v<T>) return T{0};
    else return T::Zero();
  }
};
}  // namespace detail

template <int dim>
class ParticleStore {
 public:
  static_assert(SpaceDimension<dim>);
  template <class Tag>
  using value_t = typename Tag::template type<dim>;

  ParticleStore() {
    add<field::Position>();
    add<field::ParticleKind>();
    add<field::Body>();
    add<field::Id>();
  }
  ParticleStore(const ParticleStore&) = delete;
  ParticleStore& operator=(const ParticleStore&) = delete;
  ParticleStore(ParticleStore&&) noexcept = default;
  ParticleStore& operator=(ParticleStore&&) noexcept = default;

  /// Local plus halo particles.
  Index size() const { return size_; }
  Index local_count() const { return local_; }
  Index halo_count() const { return size_ - local_; }

  template <class Tag>
  bool has() const { return find(typeid(Tag)) != nullptr; }

  /// Add a field (zero-initialised) if absent; return its values.
  template <class Tag>
  std::vector<value_t<Tag>>& add() {
    if (auto* f = find(typeid(Tag))) return typed<Tag>(*f).values;
    auto f = std::make_unique<detail::TypedFieldArray<Tag, value_t<Tag>>>();
    f->resize(static_cast<std::size_t>(size_));
    auto& values = f->values;
    fields_.push_back(std::move(f));
    return values;
  }

  /// The values of a field; throws Error naming the field if it was never added.
  template <class Tag>
  std::vector<value_t<Tag>>& get() { return typed<Tag>(require(typeid(Tag), Tag::label)).values; }
  template <class Tag>
  const std::vector<value_t<Tag>>& get() const {
    return typed<Tag>(const_cast<ParticleStore*>(this)->require(typeid(Tag), Tag::label)).values;
  }

  /// Remove a field (not one of the four every store has).
  template <class Tag>
  void remove() {
    static_assert(!std::is_same_v<Tag, field::Position> && !std::is_same_v<Tag, field::ParticleKind> &&
                  !std::is_same_v<Tag, field::Body> && !std::is_same_v<Tag, field::Id>);
    std::erase_if(fields_, [](const auto& f) { return f->tag() == typeid(Tag); });
  }

  /// Append one local particle (the halo must be empty); other fields get zero. Returns its index.
  /// Its id is the next unused id unless given.
  Index add_particle(const Vec<dim>& x, Kind kind, std::int32_t body, std::int64_t id = -1) {
    if (halo_count() != 0) throw Error("ParticleStore: cannot add a local particle while a halo is present");
    const Index i = size_;
    resize_all(size_ + 1);
    local_ = size_;
    get<field::Position>()[i] = x;
    get<field::ParticleKind>()[i] = kind;
    get<field::Body>()[i] = body;
    get<field::Id>()[i] = id >= 0 ? id : next_id_;
    next_id_ = std::max(next_id_, get<field::Id>()[i] + 1);
    return i;
  }

  /// Set the number of local particles (the halo must be empty); new particles are zero.
  void resize(Index n_local) {
    if (halo_count() != 0) throw Error("ParticleStore: cannot resize while a halo is present");
    const Index old = size_;
    resize_all(n_local);
    local_ = size_;
    auto& id = get<field::Id>();
    for (Index i = old; i < n_local; ++i) id[i] = next_id_++;
  }

  /// Append a halo copy of particle `from` of `src` (a store with the same fields).
  Index add_halo_particle(const ParticleStore& src, Index from) {
    const Index i = size_;
    resize_all(size_ + 1);
    for (auto& f : fields_) {
      const FieldArray* s = src.find(f->tag());
      if (!s) throw Error(std::string("ParticleStore: halo source lacks field '") + std::string(f->label()) + "'");
      f->copy_particle(*s, from, i);
    }
    return i;
  }
  void clear_halo() { resize_all(local_); }

  /// Reorder local particles: new particle i is old particle order[i]; every field moves with
  /// one permutation. `order` must be a permutation of [0, local_count()); the halo must be empty.
  void permute(std::span<const Index> order) {
    if (halo_count() != 0) throw Error("ParticleStore: clear the halo before reordering");
    if (static_cast<Index>(order.size()) != local_) throw Error("ParticleStore: permutation size mismatch");
    for (auto& f : fields_) f->gather(order);
  }

  /// Keep only the local particles with keep[i] true (in order); returns the old index of each
  /// kept particle.
  std::vector<Index> compact(const std::vector<bool>& keep) {
    std::vector<Index> order;
    for (Index i = 0; i < local_; ++i)
      if (keep[static_cast<std::size_t>(i)]) order.push_back(i);
    if (halo_count() != 0) throw Error("ParticleStore: clear the halo before compacting");
    for (auto& f : fields_) f->gather(order);
    size_ = local_ = static_cast<Index>(order.size());
    return order;
  }

  /// The next id add_particle() or resize() would give (checkpoints).
  std::int64_t next_id() const { return next_id_; }

  std::vector<RawField> raw_fields() const {
    std::vector<RawField> out;
    for (const auto& f : fields_) {
      RawField r{std::string(f->label()), f->scalar_type(), f->components(), {}};
      const std::size_t n = static_cast<std::size_t>(local_) * static_cast<std::size_t>(r.components) * scalar_bytes(r.type);
      const auto* p = static_cast<const unsigned char*>(f->data());
      r.bytes.assign(p, p + n);
      out.push_back(std::move(r));
    }
    return out;
  }
  /// Replace every particle by those of `fields` (one entry per field of this store, by label,
  /// of the same type; afterwards in the order of `fields`); the halo must be empty. Throws
  /// Error naming the first field that is missing, extra or of another type or size.
  void restore_raw(Index local_count, std::int64_t next_id, const std::vector<RawField>& fields) {
    if (halo_count() != 0) throw Error("ParticleStore: clear the halo before restoring");
    if (fields.size() != fields_.size()) {
      std::string have, want;
      for (const auto& f : fields_) have += (have.empty() ? "" : ", ") + std::string(f->label());
      for (const auto& r : fields) want += (want.empty() ? "" : ", ") + r.label;
      throw Error("the fields differ: this run has " + have + "; the checkpoint " + want);
    }
    std::vector<std::unique_ptr<FieldArray>> ordered;
    for (const auto& r : fields) {
      auto it = std::find_if(fields_.begin(), fields_.end(), [&](const auto& f) { return f && f->label() == r.label; });
      if (it == fields_.end()) throw Error("the checkpoint has field '" + r.label + "', which this run does not");
      auto& f = *it;
      const std::size_t n = static_cast<std::size_t>(local_count) * static_cast<std::size_t>(f->components()) *
                            scalar_bytes(f->scalar_type());
      if (f->scalar_type() != r.type || f->components() != r.components || r.bytes.size() != n)
        throw Error("field '" + r.label + "' has another type or size in the checkpoint");
      f->resize(static_cast<std::size_t>(local_count));
      std::copy(r.bytes.begin(), r.bytes.end(), static_cast<unsigned char*>(f->mutable_data()));
      ordered.push_back(std::move(f));
    }
    fields_ = std::move(ordered);
    size_ = local_ = local_count;
    next_id_ = next_id;
  }

  /// All fields, in the order they were added (for I/O).
  std::vector<const FieldArray*> fields() const {
    std::vector<const FieldArray*> out;
    for (const auto& f : fields_) out.push_back(f.get());
    return out;
  }

 private:
  FieldArray* find(std::type_index t) const {
    for (const auto& f : fields_)
      if (f->tag() == t) return f.get();
    return nullptr;
  }
  FieldArray& require(std::type_index t, std::string_view label) {
    if (auto* f = find(t)) return *f;
    throw Error("ParticleStore: field '" + std::string(label) + "' is not present");
  }
  template <class Tag>
  static detail::TypedFieldArray<Tag, value_t<Tag>>& typed(FieldArray& f) {
    return static_cast<detail::TypedFieldArray<Tag, value_t<Tag>>&>(f);
  }
  void resize_all(Index n) {
    for (auto& f : fields_) f->resize(static_cast<std::size_t>(n));
    size_ = n;
  }

  std::vector<std::unique_ptr<FieldArray>> fields_;
  Index size_ = 0;
  Index local_ = 0;
  std::int64_t next_id_ = 0;
};

extern template class ParticleStore<2>;
extern template class ParticleStore<3>;

}  // namespace ryushi
