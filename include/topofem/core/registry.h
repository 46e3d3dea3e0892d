#pragma once
// Families of interchangeable parts registered by name (as ASPECT's plugins):
// the set of registered names becomes the pattern of the parameter that
// chooses a part, and each part's description doubles as its documentation.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/input_error.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace topofem
{
  template <typename Interface, typename... CreateArgs>
  class Registry
  {
  public:
    using Creator  = std::function<std::unique_ptr<Interface>(CreateArgs...)>;
    using Declarer = std::function<void(dealii::ParameterHandler &)>;

    struct Part
    {
      std::string description;
      Creator     create;
      Declarer    declare_parameters; // may be empty
    };

    static bool
    add(const std::string &name,
        const std::string &description,
        Creator            create,
        Declarer           declare_parameters = {})
    {
      parts().emplace(name, Part{description, create, declare_parameters});
      return true;
    }

    // "a|b|c" for Patterns::Selection.
    static std::string
    names_pattern()
    {
      std::string s;
      for (const auto &[name, part] : parts())
        s += (s.empty() ? "" : "|") + name;
      return s;
    }

    // The names with their descriptions, for the documentation of the
    // parameter that chooses among them.
    static std::string
    documentation()
    {
      std::string s;
      for (const auto &[name, part] : parts())
        s += "\n'" + name + "': " + part.description;
      return s;
    }

    static void
    declare_all_parameters(dealii::ParameterHandler &prm)
    {
      for (const auto &[name, part] : parts())
        if (part.declare_parameters)
          part.declare_parameters(prm);
    }

    static std::unique_ptr<Interface>
    create(const std::string &name, CreateArgs... args)
    {
      const auto it = parts().find(name);
      if (it == parts().end())
        throw InputError("", "no part named '" + name + "' is registered; choose one of " +
                               names_pattern());
      return it->second.create(args...);
    }

    static const std::map<std::string, Part> &
    all()
    {
      return parts();
    }

  private:
    // Function-local static: safe against the static initialisation order of
    // the translation units that register parts.
    static std::map<std::string, Part> &
    parts()
    {
      static std::map<std::string, Part> registered;
      return registered;
    }
  };
} // namespace topofem

#define TOPOFEM_CONCAT_IMPL(a, b) a##b
#define TOPOFEM_CONCAT(a, b) TOPOFEM_CONCAT_IMPL(a, b)
// Registers a part at load time: TOPOFEM_REGISTER(Registry<...>, "name", "doc", creator, declarer)
#define TOPOFEM_REGISTER(RegistryType, ...)                                            \
  namespace                                                                              \
  {                                                                                      \
    [[maybe_unused]] const bool TOPOFEM_CONCAT(topofem_registered_, __COUNTER__) =          \
      RegistryType::add(__VA_ARGS__);                                                    \
  }
