// read_gltf: the file's bytes checked (container, nesting), parsed by tinygltf with images off and
// buffer files read through Sightline's own file access, its failures turned into messages that
// name the problem, then the model turned into placed meshes (gltf_scene_p.cpp).
#include "mesh/read_gltf.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <limits>
#include <new>
#include <optional>

#include <sightline/error.hpp>
#include "mesh/gltf_container_p.hpp"
#include "mesh/gltf_scene_p.hpp"
#include "mesh/read_file_p.hpp"
#include "mesh/tinygltf_p.hpp"

namespace sightline {
namespace {

// The file-system callbacks' state: where buffer files may be, and what happened to them.
struct BufferFiles {
  std::string folder;            // tinygltf's base_dir: the glTF file's folder, "." when it has none
  std::string prefix;            // folder + "/": every path tinygltf builds from it starts so
  std::string looked_for;        // the last buffer path that was not a file
  std::string read_error;        // why a buffer file could not be read (names the file)
  std::uint64_t bytes_read = 0;  // all buffer files together
};

bool buffer_file_exists(const std::string& path, void* user) {
  auto& files = *static_cast<BufferFiles*>(user);
  // tinygltf also tries the URI against the working directory; only the glTF file's folder counts.
  if (!path.starts_with(files.prefix)) return false;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return true;  // not a FIFO, device or folder
  files.looked_for = path;
  return false;
}

std::string expand_nothing(const std::string& path, void*) { return path; }  // URIs are relative paths, no ~ or $VAR

bool read_buffer_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  try {
    const std::string bytes = read_file_bytes(path);  // kMaxInputFileBytes and clear errors
    out->assign(bytes.begin(), bytes.end());
    static_cast<BufferFiles*>(user)->bytes_read += bytes.size();
    return true;
  } catch (const Error& e) {
    static_cast<BufferFiles*>(user)->read_error = e.what();
    if (err) *err += e.what();
    return false;
  }
}

// Textures are never decoded: tinygltf hands over the bytes of embedded images and nothing else.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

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

// What went wrong, in Sightline's words for the failures a user can fix; tinygltf's otherwise.
std::string describe_load_failure(const std::string& err, const BufferFiles& files) {
  if (!files.read_error.empty()) return files.read_error;  // read_file_bytes said why, naming the file
  if (const auto name = text_after(err, "File not found : ")) {
    if (name->empty()) return "a buffer has no uri (only the first buffer of a .glb may leave it out)";
    return fmt::format("buffer file '{}' not found (looked for {})", shortened(*name),
                       shortened(files.looked_for.empty() ? files.prefix + *name : files.looked_for));
  }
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
  if (const auto place = text_after(err, "parse error at ", ": "))
    return fmt::format("{}: JSON {}", *place, one_line(text_after(err, *place + ": ").value_or("")));
  return "invalid glTF: " + one_line(err);
}

// Parses the bytes with tinygltf; exceptions it lets escape (std::out_of_range on some
// malformed buffers) become Errors too.
tinygltf::Model load_model(std::string_view bytes, std::string_view json, bool binary, const std::string& subject,
                           BufferFiles& files, std::vector<std::string>& warnings) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&buffer_file_exists, &expand_nothing, &read_buffer_file, nullptr, &files});
  loader.SetImageLoader(&ignore_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    const auto size = static_cast<unsigned int>(binary ? bytes.size() : json.size());  // both checked to fit
    loaded = binary ? loader.LoadBinaryFromMemory(
                          &model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), size, files.folder)
                    : loader.LoadASCIIFromString(&model, &err, &warn, json.data(), size, files.folder);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(subject, fmt::format("invalid glTF: {}", one_line(e.what())));
  }
  if (!loaded) throw Error(subject, describe_load_failure(err, files));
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
                          MemoryLedger* ledger) {
  // Checks tinygltf does not make, or makes without saying where: before it parses anything.
  if (bytes.empty()) throw Error(subject, "the file is empty");
  const bool binary = has_glb_magic(bytes);
  const std::string_view json = binary ? check_glb_layout(bytes, subject) : bytes;
  if (json.size() > std::numeric_limits<unsigned int>::max())
    throw Error(subject, fmt::format("the JSON is {} bytes, more than the 4 GiB tinygltf reads", json.size()));
  check_json_nesting(json, subject);

  BufferFiles files;
  files.folder = base_dir.empty() ? "." : base_dir.string();
  files.prefix = files.folder.ends_with('/') ? files.folder : files.folder + "/";
  std::vector<std::string> warnings;
  const tinygltf::Model model = load_model(bytes, json, binary, subject, files, warnings);

  const GltfSource source{subject, bytes.size() + files.bytes_read, ledger};
  GltfScene scene = build_gltf_scene(model, source, binary ? "glb" : "gltf");
  scene.notes.insert(scene.notes.end(), warnings.begin(), warnings.end());
  return scene;
}

GltfScene read_gltf(const std::filesystem::path& path, MemoryLedger* ledger) {
  const std::string bytes = read_file_bytes(path);
  return read_gltf_bytes(bytes, path.string(), path.parent_path(), ledger);
}

}  // namespace sightline
