#pragma once

// Internal to the io layer: owned HDF5 identifiers, errors that name the file and the object, and
// typed reading and writing of attributes and one-dimensional datasets (snapshot_h5.cpp).

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace splitbottom::detail {

// ---- HDF5 plumbing -----------------------------------------------------------------------------

// Switches HDF5's automatic error printing off for its lifetime and restores what was there.
class QuietHdf5 {
 public:
  QuietHdf5()
  {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5 &) = delete;
  QuietHdf5 &operator=(const QuietHdf5 &) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
};

// The innermost message of HDF5's error stack (the most specific one), then clears the stack.
std::string hdf5_message();

// An owned HDF5 identifier, closed by the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle &&other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_)
  {
  }
  Handle &operator=(Handle &&other) noexcept
  {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  // Closes now and reports whether that worked (a file's close writes its metadata).
  herr_t close()
  {
    const herr_t status = id_ >= 0 ? closer_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return status;
  }
  void reset() { close(); }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Errors as "<file>: <object>: cannot <what> (HDF5: <message>)".
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}
  const std::string &file() const { return file_; }

  [[noreturn]] void fail(const std::string &object, const std::string &problem) const
  {
    if (object.empty()) throw std::runtime_error(fmt::format("{}: {}", file_, problem));
    throw std::runtime_error(fmt::format("{}: {}: {}", file_, object, problem));
  }
  [[noreturn]] void hdf5_failed(const std::string &object, const std::string &what) const
  {
    fail(object, fmt::format("cannot {} (HDF5: {})", what, hdf5_message()));
  }
  Handle check(hid_t id, Handle::Closer closer, const std::string &object,
               const std::string &what) const
  {
    if (id < 0) hdf5_failed(object, what);
    return Handle(id, closer);
  }
  void check(herr_t status, const std::string &object, const std::string &what) const
  {
    if (status < 0) hdf5_failed(object, what);
  }

 private:
  std::string file_;
};

std::string join_path(const std::string &group, std::string_view name);

Handle create_group(const Context &ctx, hid_t parent, const std::string &parent_path,
                    const std::string &name, bool track_order = false);

Handle open_group(const Context &ctx, hid_t parent, const std::string &object,
                  const std::string &name);

bool link_exists(hid_t parent, const std::string &name);

// ---- attributes --------------------------------------------------------------------------------

Handle string_type(const Context &ctx, const std::string &object);

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     hid_t file_type, hid_t memory_type, const void *data, hsize_t n = 0);

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     double value);

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     std::int64_t value);

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     const std::array<double, 3> &value);

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     const std::string &value);

Handle open_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name);

// Number of elements of an attribute (1 for a scalar), checking the class of its type.
hssize_t attribute_shape(const Context &ctx, hid_t attr, const std::string &object,
                         const char *name, H5T_class_t expected, const char *expected_name);

template <class T>
T read_number_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name)
{
  constexpr bool integer = std::is_integral_v<T>;
  const auto attr = open_attribute(ctx, loc, object, name);
  if (attribute_shape(ctx, attr.get(), object, name, integer ? H5T_INTEGER : H5T_FLOAT,
                      integer ? "an integer" : "a floating-point number") != 1)
    ctx.fail(object, fmt::format("attribute '{}' is not a single value", name));
  T value{};
  ctx.check(H5Aread(attr.get(), integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, &value), object,
            fmt::format("read the attribute '{}'", name));
  return value;
}

std::array<double, 3> read_vector_attribute(const Context &ctx, hid_t loc,
                                            const std::string &object, const char *name);

std::string read_string_attribute(const Context &ctx, hid_t loc, const std::string &object,
                                  const char *name);

// ---- datasets ----------------------------------------------------------------------------------

template <class T> struct Hdf5Type;
template <> struct Hdf5Type<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static constexpr H5T_class_t type_class = H5T_FLOAT;
};
template <> struct Hdf5Type<std::int64_t> {
  static hid_t file() { return H5T_STD_I64LE; }
  static hid_t memory() { return H5T_NATIVE_INT64; }
  static constexpr H5T_class_t type_class = H5T_INTEGER;
};
template <> struct Hdf5Type<std::int8_t> {
  static hid_t file() { return H5T_STD_I8LE; }
  static hid_t memory() { return H5T_NATIVE_INT8; }
  static constexpr H5T_class_t type_class = H5T_INTEGER;
};

struct DatasetInfo {
  const char *units = nullptr;       // the `units` attribute, none if null
  const char *description = nullptr; // the `description` attribute, none if null
};

template <class T>
void write_dataset(const Context &ctx, hid_t group, const std::string &group_path,
                   const std::string &name, const std::vector<T> &values, int deflate_level,
                   const DatasetInfo &info = {})
{
  const auto object = join_path(group_path, name);
  const hsize_t n = values.size();
  const auto space =
      ctx.check(H5Screate_simple(1, &n, nullptr), H5Sclose, object, "make a dataspace");
  const auto dcpl =
      ctx.check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, object, "create a property list");
  if (n > 0 && deflate_level > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, hsize_t{1} << 16);
    ctx.check(H5Pset_chunk(dcpl.get(), 1, &chunk), object, "set the chunk size");
    ctx.check(H5Pset_shuffle(dcpl.get()), object, "set the shuffle filter");
    ctx.check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level)), object,
              "set the deflate filter");
  }
  const auto dataset = ctx.check(H5Dcreate2(group, name.c_str(), Hdf5Type<T>::file(), space.get(),
                                            H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                 H5Dclose, object, "create the dataset");
  if (n > 0)
    ctx.check(H5Dwrite(dataset.get(), Hdf5Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                       values.data()),
              object, "write the dataset");
  if (info.units) write_attribute(ctx, dataset.get(), object, "units", std::string(info.units));
  if (info.description)
    write_attribute(ctx, dataset.get(), object, "description", std::string(info.description));
}

template <class T>
std::vector<T> read_dataset(const Context &ctx, hid_t group, const std::string &group_path,
                            const std::string &name)
{
  const auto object = join_path(group_path, name);
  if (!link_exists(group, name)) ctx.fail(group_path, fmt::format("no dataset '{}'", name));
  const auto dataset =
      ctx.check(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, object, "open the dataset");
  const auto type = ctx.check(H5Dget_type(dataset.get()), H5Tclose, object, "read its type");
  if (H5Tget_class(type.get()) != Hdf5Type<T>::type_class)
    ctx.fail(object,
             fmt::format("expected {} values",
                         Hdf5Type<T>::type_class == H5T_FLOAT ? "floating-point" : "integer"));
  const auto space = ctx.check(H5Dget_space(dataset.get()), H5Sclose, object, "read its dataspace");
  if (H5Sget_simple_extent_ndims(space.get()) != 1) ctx.fail(object, "not one-dimensional");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  std::vector<T> values(n);
  if (n > 0)
    ctx.check(
        H5Dread(dataset.get(), Hdf5Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        object, "read the dataset");
  return values;
}

// Names of a group's links, in creation order when the group tracks it, else by name.
std::vector<std::string> link_names(const Context &ctx, hid_t group, const std::string &object,
                                    bool creation_order);

} // namespace splitbottom::detail
