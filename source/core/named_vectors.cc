#include <topofem/core/named_vectors.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace topofem
{
  void
  write_named_vectors(std::ostream &out, const std::string &magic, const NamedVectors &entries)
  {
    out << magic << '\n';
    for (const auto &[name, v] : entries)
      {
        out << name << '\n' << v.size() << '\n';
        out.write(reinterpret_cast<const char *>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
        out << '\n';
      }
  }

  NamedVectors
  read_named_vectors(std::istream &in, const std::string &magic, const std::string &file)
  {
    std::string first;
    if (!std::getline(in, first) || first != magic)
      throw std::runtime_error(file + ": not a '" + magic + "' file");
    NamedVectors entries;
    for (std::string name, count; in.peek() != std::char_traits<char>::eof();)
      {
        if (!std::getline(in, name) || !std::getline(in, count))
          throw std::runtime_error(file + ": the file ends inside an entry header");
        char               *end = nullptr;
        const unsigned long n   = std::strtoul(count.c_str(), &end, 10);
        if (count.empty() || *end != '\0' || n > (1ul << 32))
          throw std::runtime_error(file + ": bad length '" + count + "' of entry '" + name + "'");
        // Read in chunks, so that a corrupt length fails at the end of the file
        // instead of allocating it up front.
        std::vector<double> v;
        for (std::size_t done = 0; done < n && in;)
          {
            const std::size_t chunk = std::min<std::size_t>(n - done, 1 << 20);
            v.resize(done + chunk);
            in.read(reinterpret_cast<char *>(v.data() + done), static_cast<std::streamsize>(chunk * sizeof(double)));
            done += chunk;
          }
        if (!in || in.get() != '\n')
          throw std::runtime_error(file + ": entry '" + name + "' is truncated");
        entries[name] = std::move(v);
      }
    return entries;
  }

  const std::vector<double> &
  named_vector(const NamedVectors &entries, const std::string &name, const std::string &file,
               const std::size_t multiple_of)
  {
    const auto it = entries.find(name);
    if (it == entries.end() || it->second.size() % multiple_of != 0)
      throw std::runtime_error(file + ": no valid entry '" + name + "'");
    return it->second;
  }
} // namespace topofem
