// read_gltf: the file's bytes checked (container, nesting), parsed by tinygltf with images off and
// buffer files read through Sightline's own file access (only inside the glTF's folder, resolved
// with std::filesystem::weakly_canonical), its failures turned into messages that name the
// problem, then the model turned into placed meshes (gltf_scene_p.cpp).
#include "mesh/read_gltf.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <limits>
#include <new>
#include <optional>
#include <system_error>
#include <vector>

#include <sightline/error.hpp>
#include "mesh/gltf_container_p.hpp"
#include "mesh/gltf_scene_p.hpp"
#include "mesh/read_file_p.hpp"
#include "mesh/tinygltf_p.hpp"

namespace sightline {
namespace {

// The text after `marker` in `text` up to `stop` (or the end), or nullopt without the marker.
std::optional<std::string> text_after(const std::string& text, std::string_view marker, std::string_view stop = "\n") {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t begin = at + marker.size();
  return text.substr(begin, text.find(stop, begin) - begin);
}

// A name from the file, cut to a readable length (a URI can be megabytes long).
std::string shortened(std::string text) { return text.size() > 200 ? text.substr(0, 200) + "..." : text; }

// tinygltf's message on one line, with the data URIs it quotes whole cut short. Plain string
// scans, no std::regex: libstdc++'s matcher recurses per character and a long URI would
// overflow the stack.
std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 5, "data:") == 0) {
      const std::size_t end = std::min(text.find_first_of(" \n", i), text.size());
      out += end - i > 32 ? "data:..." : text.substr(i, end - i);
      i = end;
    } else {
      out += text[i] == '\n' ? ' ' : text[i];
      ++i;
    }
  }
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  return shortened(out);
}

// Why a buffer file was refused or could not be read.
struct BufferFailure {
  ErrorKind kind;
  std::string detail;
};

// The file-system callbacks' state: where buffer files may be, and what happened to them.
struct BufferFiles {
  std::string folder;                      // tinygltf's base_dir: the glTF file's folder, "." when it has none
  std::string prefix;                      // folder + "/": every path tinygltf builds from it starts so
  bool allow_outside = false;              // GltfReadOptions::allow_outside_uris
  const tinygltf::Model* model = nullptr;  // being parsed: its buffer count is the current buffer's index
  std::optional<BufferFailure> failure;    // the first buffer file refused or unreadable
  std::uint64_t bytes_read = 0;            // all buffer files together
};

// A path's components without the empty one a trailing separator leaves.
std::vector<std::filesystem::path> components(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> parts;
  for (const std::filesystem::path& part : path)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// True when `inner` is `outer` or lies below it, compared component by component (so /a/bc is
// not inside /a/b). Both paths are already resolved (weakly_canonical).
bool is_within(const std::filesystem::path& outer, const std::filesystem::path& inner) {
  const auto o = components(outer), i = components(inner);
  return o.size() <= i.size() && std::equal(o.begin(), o.end(), i.begin());
}

// Why `target`, named by buffers[index].uri, may not be read; nullopt when it lies in the folder
// (symlinks followed). A path that cannot be resolved cannot be opened either: refused as such.
std::optional<BufferFailure> outside_folder(const BufferFiles& files, const std::string& uri,
                                            const std::filesystem::path& target, std::size_t index) {
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(files.folder, ec);
  if (ec)
    return BufferFailure{ErrorKind::FileIo, fmt::format("the glTF's folder {} cannot be resolved: {}",
                                                        shortened(files.folder), ec.message())};
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(target, ec);
  if (ec)
    return BufferFailure{ErrorKind::FileIo, fmt::format("buffer file '{}' cannot be resolved (looked for {}): {}",
                                                        shortened(uri), shortened(target.string()), ec.message())};
  if (is_within(folder, resolved)) return std::nullopt;
  return BufferFailure{ErrorKind::FileFormat,
                       fmt::format("buffer {}'s uri '{}' leaves the glTF's folder {} (it resolves to {}); move the "
                                   "file into that folder, or set GltfReadOptions::allow_outside_uris to read it",
                                   index, shortened(uri), shortened(folder.string()), shortened(resolved.string()))};
}

// tinygltf asks about folder + "/" + uri first and, when told no, about "./" + uri (the working
// directory). The first is always yes: whether the file may be read, and is there, is decided
// when reading, where the message can say why; so the working directory is never tried.
bool buffer_file_exists(const std::string& path, void* user) {
  return path.starts_with(static_cast<BufferFiles*>(user)->prefix);
}

std::string expand_nothing(const std::string& path, void*) { return path; }  // URIs are relative paths, no ~ or $VAR

// Reads the file of buffers[model->buffers.size()] (tinygltf appends each buffer once its data is
// read); `path` is tinygltf's folder + "/" + uri, the uri percent-decoded. The uri must resolve
// inside the folder unless that is allowed, and name a regular file (not a FIFO, device or folder).
bool read_buffer_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto& files = *static_cast<BufferFiles*>(user);
  const std::string uri = path.substr(files.prefix.size());  // buffer_file_exists admits only such paths
  const std::filesystem::path target = std::filesystem::path(files.folder) / uri;  // an absolute uri stays absolute
  const auto refuse = [&](BufferFailure failure) {
    if (err) *err += failure.detail;
    if (!files.failure) files.failure = std::move(failure);
    return false;
  };
  // A data URI reaches here only when tinygltf does not decode it (not base64, or another type).
  if (uri.starts_with("data:"))
    return refuse({ErrorKind::FileFormat,
                   fmt::format("buffer {}'s uri '{}' is a data URI that is not read: embedded buffers are "
                               "'data:application/octet-stream;base64,...' or 'data:application/gltf-buffer;base64,...'",
                               files.model->buffers.size(), shortened(uri))});
  // Containment first: a file outside the folder is refused whether or not it exists.
  if (!files.allow_outside)
    if (auto refusal = outside_folder(files, uri, target, files.model->buffers.size())) return refuse(*refusal);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(target, ec))
    return refuse({ErrorKind::FileIo, fmt::format("buffer file '{}' not found (looked for {})", shortened(uri),
                                                  shortened(target.string()))});
  try {
    const std::string bytes = read_file_bytes(target);  // kMaxInputFileBytes and clear errors
    out->assign(bytes.begin(), bytes.end());
    files.bytes_read += bytes.size();
    return true;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    return refuse({e.kind(), e.what()});  // read_file_bytes names the buffer file
  }
}

// Textures are never decoded: tinygltf hands over the bytes of embedded images and nothing else.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// tinygltf's message for a failure the buffer callbacks did not see, in Sightline's words.
std::string describe_parse_failure(const std::string& err) {
  if (text_after(err, "File not found : "))  // only an empty uri: buffer_file_exists admits every other
    return "a buffer has no uri (only the first buffer of a .glb may leave it out)";
  if (const auto path = text_after(err, "File size mismatch : ", ", requestedBytes "))
    return fmt::format("buffer file '{}' has {} bytes but its buffer declares byteLength {}", shortened(*path),
                       text_after(err, ", but got ").value_or("?"),
                       text_after(err, ", requestedBytes ", ",").value_or("?"));
  if (const auto path = text_after(err, "File is empty : "))
    return fmt::format("buffer file '{}' is empty", shortened(*path));
  if (err.find("Failed to decode 'uri'") != std::string::npos && err.find("in Buffer") != std::string::npos)
    return "a buffer's data URI is not base64 of exactly its byteLength bytes";
  if (const auto declared = text_after(err, "`byteLength' = ", ","))
    return fmt::format("a buffer declares byteLength {} but the .glb's BIN chunk has {} bytes", *declared,
                       text_after(err, "binary size = ").value_or("?"));
  if (err.find("GLB with empty BIN chunk") != std::string::npos)
    return "a buffer has no uri but the .glb has no BIN chunk";
  // tinygltf refuses JSON under 4 bytes before parsing it ("{}" is valid JSON, and no glTF).
  if (err.find("JSON string too short") != std::string::npos)
    return "invalid glTF: \"asset\" object not found (the JSON is under 4 bytes)";
  if (const auto place = text_after(err, "parse error at ", ": "))
    return fmt::format("{}: JSON {}", *place, one_line(text_after(err, *place + ": ").value_or("")));
  return "invalid glTF: " + one_line(err);
}

// What went wrong, in Sightline's words for the failures a user can fix; tinygltf's otherwise.
// A buffer file the callbacks refused keeps its kind; everything else is the content: FileFormat.
Error describe_load_failure(const std::string& subject, const std::string& err, const BufferFiles& files) {
  if (files.failure) return Error(files.failure->kind, subject, files.failure->detail);
  return Error(ErrorKind::FileFormat, subject, describe_parse_failure(err));
}

// Parses the bytes with tinygltf; exceptions it lets escape (std::out_of_range on some
// malformed buffers) become Errors too.
tinygltf::Model load_model(std::string_view bytes, std::string_view json, bool binary, const std::string& subject,
                           BufferFiles& files, std::vector<std::string>& warnings) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&buffer_file_exists, &expand_nothing, &read_buffer_file, nullptr, &files});
  loader.SetImageLoader(&ignore_image, nullptr);
  tinygltf::Model model;
  files.model = &model;
  std::string err, warn;
  bool loaded = false;
  try {
    const auto size = static_cast<unsigned int>(binary ? bytes.size() : json.size());  // both checked to fit
    loaded = binary ? loader.LoadBinaryFromMemory(
                          &model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), size, files.folder)
                    : loader.LoadASCIIFromString(&model, &err, &warn, json.data(), size, files.folder);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const Error&) {
    throw;  // from read_buffer_file: an internal error passed through
  } catch (const std::exception& e) {
    throw Error(ErrorKind::FileFormat, subject, fmt::format("invalid glTF: {}", one_line(e.what())));
  }
  if (!loaded) throw describe_load_failure(subject, err, files);
  // On success tinygltf may still report what it dropped (a primitive without attributes, ...).
  for (const std::string& text : {err, warn})
    if (!one_line(text).empty()) warnings.push_back("tinygltf: " + one_line(text));
  return model;
}

}  // namespace

bool is_gltf_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

GltfScene read_gltf_bytes(std::string_view bytes, const std::string& subject, const std::filesystem::path& base_dir,
                          MemoryLedger* ledger, const GltfReadOptions& options) {
  // Checks tinygltf does not make, or makes without saying where: before it parses anything.
  if (bytes.empty()) throw Error(ErrorKind::FileFormat, subject, "the file is empty");
  const bool binary = has_glb_magic(bytes);
  const std::string_view json = binary ? check_glb_layout(bytes, subject) : bytes;
  if (json.size() > std::numeric_limits<unsigned int>::max())
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("the JSON is {} bytes, more than the 4 GiB tinygltf reads", json.size()));
  check_json_nesting(json, subject);

  BufferFiles files;
  files.folder = base_dir.empty() ? "." : base_dir.string();
  files.prefix = files.folder.ends_with('/') ? files.folder : files.folder + "/";
  files.allow_outside = options.allow_outside_uris;
  std::vector<std::string> warnings;
  const tinygltf::Model model = load_model(bytes, json, binary, subject, files, warnings);

  const GltfSource source{subject, bytes.size() + files.bytes_read, ledger};
  GltfScene scene = build_gltf_scene(model, source, binary ? "glb" : "gltf");
  scene.notes.insert(scene.notes.end(), warnings.begin(), warnings.end());
  return scene;
}

GltfScene read_gltf(const std::filesystem::path& path, MemoryLedger* ledger, const GltfReadOptions& options) {
  const std::string bytes = read_file_bytes(path);
  return read_gltf_bytes(bytes, path.string(), path.parent_path(), ledger, options);
}

}  // namespace sightline
