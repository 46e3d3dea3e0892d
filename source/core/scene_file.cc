#include <topofem/core/input_error.h>
#include <topofem/core/scene_file.h>
#include <topofem/core/input_file.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace topofem
{
  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto begin = s.find_first_not_of(" \t\r\n");
      if (begin == std::string::npos)
        return "";
      const auto end = s.find_last_not_of(" \t\r\n");
      return s.substr(begin, end - begin + 1);
    }

    // ParameterHandler mangles every character outside [a-zA-Z0-9] into "_xx"
    // (two hex digits) in its property tree and JSON output.
    std::string
    demangle(const std::string &s)
    {
      std::string out;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i] == '_' && i + 2 < s.size())
          {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
          }
        else
          out += s[i];
      return out;
    }

    // The declared parameters as a tree of subsections and entries.
    struct DeclaredEntry
    {
      std::string pattern, default_value, documentation;
    };

    struct DeclaredSection
    {
      std::map<std::string, DeclaredSection> subsections;
      std::map<std::string, std::string>     entries; // name -> pattern description
      std::map<std::string, DeclaredEntry>   details;
    };

    void
    build_declared(const boost::property_tree::ptree &tree, DeclaredSection &section)
    {
      for (const auto &[key, child] : tree)
        {
          const std::string name = demangle(key);
          if (child.get_child_optional("value"))
            {
              section.entries[name] = child.get<std::string>("pattern_description", "");
              section.details[name] = {section.entries[name],
                                       child.get<std::string>("default_value", ""),
                                       child.get<std::string>("documentation", "")};
            }
          else
            build_declared(child, section.subsections[name]);
        }
    }

    // Wraps text into '# ' comment lines of at most 78 characters.
    void
    print_comment(std::ostream &out, const std::string &indent, const std::string &text)
    {
      std::istringstream in(text);
      for (std::string paragraph; std::getline(in, paragraph);)
        {
          std::istringstream words(paragraph);
          std::string        line;
          for (std::string w; words >> w;)
            {
              if (!line.empty() && indent.size() + line.size() + w.size() + 3 > 78)
                {
                  out << indent << "# " << line << '\n';
                  line.clear();
                }
              line += (line.empty() ? "" : " ") + w;
            }
          out << indent << "# " << line << '\n';
        }
    }

    void
    print_section(std::ostream &out, const DeclaredSection &section, const std::string &indent)
    {
      for (const auto &[name, entry] : section.details)
        {
          print_comment(out, indent, entry.documentation);
          print_comment(out, indent, "Allowed: " + entry.pattern);
          out << indent << "set " << name << " = " << entry.default_value << "\n\n";
        }
      for (const auto &[name, sub] : section.subsections)
        {
          out << indent << "subsection " << name << "\n";
          print_section(out, sub, indent + "  ");
          out << indent << "end\n\n";
        }
    }

    DeclaredSection
    declared_parameters(const dealii::ParameterHandler &prm)
    {
      std::stringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::JSON);
      boost::property_tree::ptree tree;
      boost::property_tree::read_json(json, tree);
      DeclaredSection root;
      build_declared(tree, root);
      return root;
    }

    template <typename Map>
    std::string
    suggestions(const std::string &name, const Map &candidates)
    {
      std::vector<std::pair<unsigned int, std::string>> ranked;
      std::string                                       lower_name = name;
      std::transform(lower_name.begin(), lower_name.end(), lower_name.begin(), ::tolower);
      for (const auto &[candidate, unused] : candidates)
        {
          std::string lower = candidate;
          std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
          unsigned int d = edit_distance(lower_name, lower);
          if (lower.find(lower_name) != std::string::npos ||
              lower_name.find(lower) != std::string::npos)
            d = std::min<unsigned int>(d, 2);
          ranked.emplace_back(d, candidate);
        }
      std::sort(ranked.begin(), ranked.end());
      std::string s;
      const unsigned int limit = std::max<unsigned int>(3, name.size() / 3);
      for (std::size_t i = 0; i < ranked.size() && i < 3; ++i)
        if (ranked[i].first <= limit)
          s += (s.empty() ? "" : ", ") + ("'" + ranked[i].second + "'");
      return s.empty() ? "" : " Did you mean " + s + "?";
    }

    // Full paths of every entry named `name` anywhere in the tree.
    void
    find_entry_elsewhere(const DeclaredSection   &section,
                         const std::string       &name,
                         const std::string       &path,
                         std::vector<std::string> &found)
    {
      if (section.entries.count(name))
        found.push_back(path.empty() ? name : path + "/" + name);
      for (const auto &[sub, child] : section.subsections)
        find_entry_elsewhere(child, name, path.empty() ? sub : path + "/" + sub, found);
    }

    std::string
    available(const DeclaredSection &section)
    {
      std::string s;
      for (const auto &[name, unused] : section.entries)
        s += (s.empty() ? "" : ", ") + ("'" + name + "'");
      for (const auto &[name, unused] : section.subsections)
        s += (s.empty() ? "" : ", ") + ("subsection '" + name + "'");
      return s;
    }
  } // namespace

  bool
  print_documented_parameters(const dealii::ParameterHandler &prm, std::ostream &out,
                              const std::string &section_path)
  {
    const DeclaredSection  all     = declared_parameters(prm);
    const DeclaredSection *section = &all;
    std::vector<std::string> path;
    std::stringstream      p(section_path);
    for (std::string part; std::getline(p, part, '/');)
      {
        const auto it = section->subsections.find(part);
        if (it == section->subsections.end())
          return false;
        section = &it->second;
        path.push_back(part);
      }
    std::string indent;
    for (const auto &name : path)
      {
        out << indent << "subsection " << name << "\n";
        indent += "  ";
      }
    print_section(out, *section, indent);
    for (std::size_t i = path.size(); i-- > 0;)
      out << std::string(2 * i, ' ') << "end\n";
    return true;
  }

  std::string
  entry_path(const std::vector<std::string> &subsections, const std::string &name)
  {
    std::string path;
    for (const auto &s : subsections)
      path += s + "/";
    return path + name;
  }

  unsigned int
  edit_distance(const std::string &a, const std::string &b)
  {
    std::vector<unsigned int> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
      previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
      {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
          current[j] = std::min({previous[j] + 1,
                                 current[j - 1] + 1,
                                 previous[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
        std::swap(previous, current);
      }
    return previous[b.size()];
  }

  void
  SceneFile::parse(const std::filesystem::path &file,
                   std::vector<std::string>    &subsections,
                   std::vector<Entry>          &entries,
                   unsigned int                 include_depth)
  {
    if (include_depth > 20)
      throw InputError("", file.string() + ": includes nest deeper than 20 levels (a cycle?)");
    std::ifstream in(file);
    if (!in)
      throw InputError("", "cannot open scene file '" + file.string() + "'" +
                             (path_exists(file) ? " (not readable)" : " (no such file)"));
    files_read.push_back(file);

    const std::size_t depth_at_start = subsections.size();
    std::string       raw;
    unsigned int      line_number = 0;
    while (std::getline(in, raw))
      {
        ++line_number;
        const unsigned int first_line = line_number;
        // A trailing backslash continues the line.
        std::string line = raw;
        while (!trim(line).empty() && trim(line).back() == '\\')
          {
            line = trim(line);
            line.pop_back();
            std::string next;
            if (!std::getline(in, next))
              break;
            ++line_number;
            line += " " + trim(next);
          }
        const auto comment = line.find('#');
        if (comment != std::string::npos)
          line = line.substr(0, comment);
        line = trim(line);
        if (line.empty())
          continue;

        const std::string here = file.string() + ":" + std::to_string(first_line) + ": ";
        std::istringstream words(line);
        std::string        keyword;
        words >> keyword;
        std::string rest = trim(line.substr(keyword.size()));

        if (keyword == "subsection")
          {
            if (rest.empty())
              throw InputError("", here + "'subsection' needs a name");
            subsections.push_back(rest);
            // An entry without a name: checks that the subsection exists even if empty.
            entries.push_back({subsections, "", "", {file.string(), first_line}});
          }
        else if (keyword == "end")
          {
            if (subsections.size() <= depth_at_start)
              throw InputError("", here + "'end' without a matching 'subsection'");
            subsections.pop_back();
          }
        else if (keyword == "set")
          {
            const auto equal = rest.find('=');
            if (equal == std::string::npos)
              throw InputError("", here + "expected 'set Name = value', found '" + line + "'");
            Entry e;
            e.subsections = subsections;
            e.name        = trim(rest.substr(0, equal));
            e.value       = trim(rest.substr(equal + 1));
            e.where       = {file.string(), first_line};
            if (e.name.empty())
              throw InputError("", here + "'set' without an entry name");
            entries.push_back(e);
          }
        else if (keyword == "include")
          {
            std::filesystem::path included = rest;
            if (included.is_relative())
              included = file.parent_path() / included;
            if (!path_exists(included))
              throw InputError("", here + "included file '" + included.string() +
                                     "' does not exist");
            parse(included, subsections, entries, include_depth + 1);
          }
        else
          throw InputError("", here + "cannot understand '" + line +
                                 "': expected 'set', 'subsection', 'end' or 'include'");
      }
    if (subsections.size() != depth_at_start)
      throw InputError("", file.string() + ": subsection '" + subsections.back() +
                             "' is not closed by 'end' before the end of the file");
  }

  void
  SceneFile::read(const std::filesystem::path &file, dealii::ParameterHandler &prm)
  {
    main_file = file;
    files_read.clear();
    locations.clear();
    std::vector<std::string> subsections;
    std::vector<Entry>       entries;
    parse(file, subsections, entries, 0);

    const DeclaredSection declared = declared_parameters(prm);
    for (const Entry &e : entries)
      {
        const std::string here =
          e.where.file + ":" + std::to_string(e.where.line) + ": ";
        const DeclaredSection *section = &declared;
        std::string            path;
        for (const std::string &sub : e.subsections)
          {
            const auto it = section->subsections.find(sub);
            if (it == section->subsections.end())
              throw InputError(entry_path(e.subsections, e.name),
                               here + "unknown subsection '" + sub + "'" +
                                 (path.empty() ? "" : " in '" + path + "'") + "." +
                                 suggestions(sub, section->subsections) +
                                 " Allowed here: " + available(*section) + ".");
            section = &it->second;
            path += (path.empty() ? "" : "/") + sub;
          }
        if (e.name.empty())
          continue;
        const auto entry = section->entries.find(e.name);
        if (entry == section->entries.end())
          {
            std::vector<std::string> elsewhere;
            find_entry_elsewhere(declared, e.name, "", elsewhere);
            std::string message = here + "unknown entry '" + e.name + "'" +
                                  (path.empty() ? " at the top level" : " in subsection '" + path + "'") +
                                  "." + suggestions(e.name, section->entries);
            if (!elsewhere.empty())
              message += " An entry of that name exists as '" + elsewhere.front() + "'.";
            message += " Allowed here: " + available(*section) + ".";
            throw InputError(entry_path(e.subsections, e.name), message);
          }

        // File names are relative to the scene file that sets them.
        std::string value = e.value;
        if (entry->second.rfind("[FileName", 0) == 0 && !value.empty() &&
            std::filesystem::path(value).is_relative())
          value = (std::filesystem::path(e.where.file).parent_path() / value).lexically_normal().string();

        for (const std::string &sub : e.subsections)
          prm.enter_subsection(sub);
        try
          {
            prm.set(e.name, value);
            // Patterns::Double accepts what strtod reads, also values beyond double
            // precision ("1e-400"); reading them back would fail later, unlocated.
            if (entry->second.rfind("[Double", 0) == 0)
              (void)std::stod(value);
          }
        catch (...)
          {
            for (std::size_t i = 0; i < e.subsections.size(); ++i)
              prm.leave_subsection();
            throw InputError(entry_path(e.subsections, e.name),
                             here + "entry '" + entry_path(e.subsections, e.name) +
                               "': the value '" + e.value + "' is not allowed. Allowed: " +
                               entry->second + ".");
          }
        for (std::size_t i = 0; i < e.subsections.size(); ++i)
          prm.leave_subsection();
        locations[entry_path(e.subsections, e.name)] = e.where;
      }
  }

  const SceneFile::Location *
  SceneFile::location(const std::string &path) const
  {
    const auto it = locations.find(path);
    if (it != locations.end())
      return &it->second;
    // Parts name their entries relative to their own subsection: accept a
    // unique suffix match.
    const Location *found = nullptr;
    for (const auto &[full, where] : locations)
      if (full.size() > path.size() && full.compare(full.size() - path.size(), path.size(), path) == 0 &&
          full[full.size() - path.size() - 1] == '/')
        {
          if (found)
            return nullptr;
          found = &where;
        }
    return found;
  }

  std::string
  SceneFile::where(const std::string &path) const
  {
    if (const Location *l = location(path))
      return l->file + ":" + std::to_string(l->line) + ": ";
    return main_file.string() + ": ";
  }
} // namespace topofem
