#include "common/command_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/parse_number.h"
#include "core/version.h"
#include "level/level_schema.h"

namespace tarn::apps {

namespace {

std::string on_one_line(const std::string& text) {
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      if (!line.empty() && line.back() != ' ') line += "; ";
    } else {
      line += c;
    }
  }
  while (!line.empty() && (line.back() == ' ' || line.back() == ';'))
    line.pop_back();
  return line;
}

std::string format_bound(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// Usage line first, then the blurb, the options and the footer; CLI11's own layout otherwise.
class ToolFormatter : public CLI::Formatter {
 public:
  explicit ToolFormatter(const detail::ToolText& text) : text_(text) { column_width(24); }

  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode mode) const override {
    std::string out = std::string("usage: ") + text_.usage + "\n";
    if (text_.about && *text_.about) out += std::string(text_.about) + "\n";
    out += make_positionals(app);
    out += make_groups(app, mode);
    if (text_.footer && *text_.footer) out += text_.footer;
    return out;
  }

 private:
  detail::ToolText text_;
};

std::unique_ptr<CLI::App> make_app(const detail::ToolText& text, bool keeps_rest,
                                   const std::function<void(CLI::App&)>& declare) {
  auto app = std::make_unique<CLI::App>();
  app->formatter(std::make_shared<ToolFormatter>(text));
  app->set_help_flag("-h,--help", "this text");
  // CLI11 throws CallForVersion for it; the text itself is printed by run_tool.
  app->set_version_flag("--version", std::string(kVersion), "the version, and exit");
  // Unknown arguments are left over rather than thrown, so they are refused here, by name.
  app->allow_extras();
  if (keeps_rest) app->prefix_command();
  app->option_defaults()->group("Options");
  declare(*app);
  return app;
}

// CLI11 echoes what was typed in some of its messages ("Could not convert: --headless = ..."
// for a switch given a value): with a control byte or non-ASCII in it, the whole text is shown
// escaped (a JSON string), so nothing typed reaches the terminal raw.
std::string escaped_if_unprintable(const std::string& text) {
  const bool printable_ascii = std::all_of(text.begin(), text.end(), [](char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return byte >= 0x20 && byte < 0x7f;
  });
  return printable_ascii ? text : schema::json_literal(text);
}

// CLI11's errors read "--size: ..." (the option first) for everything the declarations here can
// raise; the option's own words are kept, CLI11's are replaced by the project's.
Error from_cli11(const CLI::ParseError& error, const CLI::App& app) {
  const std::string message = on_one_line(error.what());
  const size_t colon = message.find(": ");
  if (colon == std::string::npos || message.find(' ') < colon)
    return Error{"", "", escaped_if_unprintable(message)};
  const std::string option = message.substr(0, colon);
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
    // The only mismatch a one-value option raises: its value is missing.
    const CLI::Option* declared = app.get_option_no_throw(option);
    const std::string placeholder = declared ? declared->get_type_name() : "";
    return Error{"", option, "needs a value" + (placeholder.empty() ? "" : " " + placeholder)};
  }
  return Error{"", schema::printable(option), escaped_if_unprintable(message.substr(colon + 2))};
}

}  // namespace

std::string version_text(const char* usage) {
  const std::string line = usage;
  return line.substr(0, line.find(' ')) + " (tarn) " + kVersion + "\n";
}

int report(const Error& error) {
  std::fprintf(stderr, "error: %s\n", on_one_line(error.message()).c_str());
  return 1;
}

bool NumberRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (min_open ? value <= min : value < min) return false;
  if (max_open ? value >= max : value > max) return false;
  return true;
}

std::string NumberRange::text() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("in ") + (min_open ? "(" : "[") + format_bound(min) + ", " +
           format_bound(max) + (max_open ? ")" : "]");
  }
  if (has_min) return (min_open ? "above " : "at least ") + format_bound(min);
  if (has_max) return (max_open ? "below " : "at most ") + format_bound(max);
  return "a finite number";
}

std::string one_of(const std::vector<std::string>& names) {
  std::string text;
  for (size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? " or " : ", ";
    text += names[k];
  }
  return text;
}

namespace detail {

Status parse_args(const ToolText& text, bool keeps_rest,
                  const std::function<void(CLI::App&)>& declare,
                  const std::vector<std::string>& args,
                  const std::function<Status(const Parsed&)>& after) {
  const auto app = make_app(text, keeps_rest, declare);
  Parsed parsed;
  parsed.given = [&app](const std::string& name) { return app->count(name) > 0; };
  try {
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app->parse(reversed);
  } catch (const CLI::CallForHelp&) {
    parsed.help = true;
    return after(parsed);
  } catch (const CLI::CallForVersion&) {
    parsed.version = true;
    return after(parsed);
  } catch (const CLI::ParseError& error) {
    return from_cli11(error, *app);
  }
  std::vector<std::string> left = app->remaining();
  if (keeps_rest) {
    parsed.rest = std::move(left);
    if (!parsed.rest.empty() && parsed.rest.front().starts_with("-") && parsed.rest.front() != "-")
      return Error{"", schema::printable(parsed.rest.front()), "unknown option (see --help)"};
  } else if (!left.empty()) {
    // Echoed quoted and escaped when it is not plain text (a line break, an escape sequence).
    const std::string& extra = left.front();
    const std::string shown = schema::printable(extra);
    if (extra.starts_with("-") && extra.size() > 1)
      return Error{"", shown, "unknown option (see --help)"};
    const auto positionals =
        app->get_options([](const CLI::Option* o) { return o->get_positional(); });
    if (positionals.empty()) return Error{"", shown, "unexpected argument (see --help)"};
    return Error{"", shown, "only one " + positionals.front()->get_name() + " may be given"};
  }
  return after(parsed);
}

std::string help_text(const ToolText& text, const std::function<void(CLI::App&)>& declare) {
  return make_app(text, false, declare)->help();
}

}  // namespace detail

void add_value(CLI::App& app, const std::string& name, const std::string& placeholder,
               const std::string& help, std::function<std::string(const std::string&)> take,
               Repeats repeats) {
  CLI::Option* option = app.add_option(
      name,
      [name, repeats, take = std::move(take)](const CLI::results_t& values) {
        if (repeats == Repeats::kNo && values.size() > 1)
          throw CLI::ValidationError(name, "given more than once");
        for (const std::string& value : values) {
          if (std::string refusal = take(value); !refusal.empty())
            throw CLI::ValidationError(name, refusal);
        }
        return true;
      },
      help);
  // Every use is collected and handed to the callback above, which decides about repeats.
  option->type_name(placeholder)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void add_flag(CLI::App& app, const std::string& name, bool& target, const std::string& help) {
  app.add_flag(name, target, help);
}

void add_positional(CLI::App& app, const std::string& name, std::string& target,
                    const std::string& help) {
  add_value(app, name, "", help, [&target](const std::string& text) {
    target = text;
    return std::string();
  });
}

namespace {

// The number type behind a field: int for int and std::optional<int>.
template <typename T>
struct NumberOf {
  using type = T;
};
template <typename T>
struct NumberOf<std::optional<T>> {
  using type = T;
};

template <typename T>
std::optional<T> number_in(const std::string& text, const NumberRange& range) {
  const auto value = parse_number<T>(text);
  if (!value || !range.contains(static_cast<double>(*value))) return std::nullopt;
  return value;
}

}  // namespace

template <typename Target>
void add_number(CLI::App& app, const std::string& name, const std::string& placeholder,
                Target& target, const NumberRange& range, const std::string& what,
                const std::string& help) {
  using T = typename NumberOf<Target>::type;
  const std::string refusal = "needs " + what + ", " + range.text();
  add_value(app, name, placeholder, help + "; " + range.text(),
            [&target, range, refusal](const std::string& text) {
              const std::optional<T> value = number_in<T>(text, range);
              if (!value) return refusal;
              target = *value;
              return std::string();
            });
}

template void add_number(CLI::App&, const std::string&, const std::string&, int&,
                         const NumberRange&, const std::string&, const std::string&);
template void add_number(CLI::App&, const std::string&, const std::string&, std::optional<int>&,
                         const NumberRange&, const std::string&, const std::string&);
template void add_number(CLI::App&, const std::string&, const std::string&, float&,
                         const NumberRange&, const std::string&, const std::string&);
template void add_number(CLI::App&, const std::string&, const std::string&, std::optional<float>&,
                         const NumberRange&, const std::string&, const std::string&);
template void add_number(CLI::App&, const std::string&, const std::string&, double&,
                         const NumberRange&, const std::string&, const std::string&);
template void add_number(CLI::App&, const std::string&, const std::string&, std::optional<double>&,
                         const NumberRange&, const std::string&, const std::string&);

namespace {

template <typename Target>
void add_text_to(CLI::App& app, const std::string& name, const std::string& placeholder,
                 Target& target, const std::string& refusal, const std::string& help,
                 const std::string& suffix) {
  add_value(app, name, placeholder, help, [&target, refusal, suffix](const std::string& text) {
    if (text.empty() || text.size() <= suffix.size() || !text.ends_with(suffix)) return refusal;
    target = text;
    return std::string();
  });
}

}  // namespace

void add_text(CLI::App& app, const std::string& name, const std::string& placeholder,
              std::string& target, const std::string& refusal, const std::string& help,
              const std::string& suffix) {
  add_text_to(app, name, placeholder, target, refusal, help, suffix);
}
void add_text(CLI::App& app, const std::string& name, const std::string& placeholder,
              std::optional<std::string>& target, const std::string& refusal,
              const std::string& help, const std::string& suffix) {
  add_text_to(app, name, placeholder, target, refusal, help, suffix);
}

void add_choice(CLI::App& app, const std::string& name, const std::string& placeholder,
                const std::vector<std::string>& names, std::function<void(size_t index)> take,
                const std::string& help) {
  add_value(app, name, placeholder, help, [names, take = std::move(take)](const std::string& text) {
    for (size_t k = 0; k < names.size(); ++k) {
      if (text == names[k]) {
        take(k);
        return std::string();
      }
    }
    return "must be " + one_of(names);
  });
}

void add_size_option(CLI::App& app, int& width, int& height, const std::string& help) {
  add_value(app, "--size", "WxH", help, [&width, &height](const std::string& text) {
    const auto size = parse_pixel_size(text);
    if (!size) {
      return "expected WxH like 1280x720, each side between 16 and 8192 pixels, got " +
             schema::json_literal(text);
    }
    width = size->width;
    height = size->height;
    return std::string();
  });
}

}  // namespace tarn::apps
