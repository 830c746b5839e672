#include "io/hdf5_file.hpp"

namespace splitbottom::detail {

std::string hdf5_message()
{
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t *error, void *data) -> herr_t {
        if (n == 0 && error && error->desc) *static_cast<std::string *>(data) = error->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message.empty() ? std::string("no HDF5 message") : message;
}

std::string join_path(const std::string &group, std::string_view name)
{
  return group == "/" ? fmt::format("/{}", name) : fmt::format("{}/{}", group, name);
}

Handle create_group(const Context &ctx, hid_t parent, const std::string &parent_path,
                    const std::string &name, bool track_order)
{
  const auto object = join_path(parent_path, name);
  Handle gcpl;
  if (track_order) {
    gcpl = ctx.check(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, object, "create a property list");
    ctx.check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
              object, "track the creation order");
  }
  return ctx.check(
      H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl ? gcpl.get() : H5P_DEFAULT, H5P_DEFAULT),
      H5Gclose, object, "create the group");
}

Handle open_group(const Context &ctx, hid_t parent, const std::string &object,
                  const std::string &name)
{
  return ctx.check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, object, "open the group");
}

bool link_exists(hid_t parent, const std::string &name)
{
  return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

Handle string_type(const Context &ctx, const std::string &object)
{
  auto type = ctx.check(H5Tcopy(H5T_C_S1), H5Tclose, object, "make a string type");
  ctx.check(H5Tset_size(type.get(), H5T_VARIABLE), object, "make a string type");
  ctx.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), object, "make a string type");
  return type;
}

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     hid_t file_type, hid_t memory_type, const void *data, hsize_t n)
{
  const auto what = fmt::format("attribute '{}'", name);
  auto space =
      n == 0 ? ctx.check(H5Screate(H5S_SCALAR), H5Sclose, object, "make a dataspace")
             : ctx.check(H5Screate_simple(1, &n, nullptr), H5Sclose, object, "make a dataspace");
  auto attr = ctx.check(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, object, "create the " + what);
  ctx.check(H5Awrite(attr.get(), memory_type, data), object, "write the " + what);
}

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     double value)
{
  write_attribute(ctx, loc, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     std::int64_t value)
{
  write_attribute(ctx, loc, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     const std::array<double, 3> &value)
{
  write_attribute(ctx, loc, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value.data(), 3);
}

void write_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name,
                     const std::string &value)
{
  const auto type = string_type(ctx, object);
  const char *text = value.c_str();
  write_attribute(ctx, loc, object, name, type.get(), type.get(), &text);
}

Handle open_attribute(const Context &ctx, hid_t loc, const std::string &object, const char *name)
{
  if (H5Aexists(loc, name) <= 0) ctx.fail(object, fmt::format("no attribute '{}'", name));
  return ctx.check(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, object,
                   fmt::format("open the attribute '{}'", name));
}

hssize_t attribute_shape(const Context &ctx, hid_t attr, const std::string &object,
                         const char *name, H5T_class_t expected, const char *expected_name)
{
  const auto type = ctx.check(H5Aget_type(attr), H5Tclose, object, "read an attribute type");
  if (H5Tget_class(type.get()) != expected)
    ctx.fail(object, fmt::format("attribute '{}' is not {}", name, expected_name));
  const auto space =
      ctx.check(H5Aget_space(attr), H5Sclose, object, "read an attribute's dataspace");
  return H5Sget_simple_extent_npoints(space.get());
}

std::array<double, 3> read_vector_attribute(const Context &ctx, hid_t loc,
                                            const std::string &object, const char *name)
{
  const auto attr = open_attribute(ctx, loc, object, name);
  if (attribute_shape(ctx, attr.get(), object, name, H5T_FLOAT, "floating-point") != 3)
    ctx.fail(object, fmt::format("attribute '{}' does not hold 3 values", name));
  std::array<double, 3> value{};
  ctx.check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, value.data()), object,
            fmt::format("read the attribute '{}'", name));
  return value;
}

std::string read_string_attribute(const Context &ctx, hid_t loc, const std::string &object,
                                  const char *name)
{
  const auto attr = open_attribute(ctx, loc, object, name);
  if (attribute_shape(ctx, attr.get(), object, name, H5T_STRING, "a string") != 1)
    ctx.fail(object, fmt::format("attribute '{}' is not a single string", name));
  const auto what = fmt::format("read the attribute '{}'", name);
  const auto file_type = ctx.check(H5Aget_type(attr.get()), H5Tclose, object, what);
  if (H5Tis_variable_str(file_type.get()) > 0) {
    const auto type = string_type(ctx, object);
    char *text = nullptr;
    ctx.check(H5Aread(attr.get(), type.get(), &text), object, what);
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(file_type.get());
  auto type = ctx.check(H5Tcopy(H5T_C_S1), H5Tclose, object, what);
  ctx.check(H5Tset_size(type.get(), size), object, what);
  std::string value(size, '\0');
  ctx.check(H5Aread(attr.get(), type.get(), value.data()), object, what);
  value.resize(std::min(value.find('\0'), value.size()));
  return value;
}

std::vector<std::string> link_names(const Context &ctx, hid_t group, const std::string &object,
                                    bool creation_order)
{
  std::vector<std::string> names;
  hsize_t index = 0;
  ctx.check(H5Literate(
                group, creation_order ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME, H5_ITER_INC, &index,
                [](hid_t, const char *name, const H5L_info_t *, void *data) -> herr_t {
                  static_cast<std::vector<std::string> *>(data)->emplace_back(name);
                  return 0;
                },
                &names),
            object, "list the group");
  return names;
}

} // namespace splitbottom::detail
