// vlmfig_consumer CASE.toml - analyse a case with the installed library and
// print the result as JSON (the text `vlmfig run CASE.toml --format json`
// prints), or the error and exit 2 for a bad case.
#include <exception>
#include <iostream>

#include <vlmfig/analysis.hpp>
#include <vlmfig/io/toml_reader.hpp>
#include <vlmfig/io/writers.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: vlmfig_consumer CASE.toml\n";
    return 2;
  }
  try {
    const vlmfig::Case c = vlmfig::io::read_case_file(argv[1]);
    const vlmfig::Result r = vlmfig::analyze(c);
    std::cout << vlmfig::io::write_json(r);
    return 0;
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig_consumer: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::InputError& e) {
    std::cerr << "vlmfig_consumer: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig_consumer: " << e.what() << "\n";
    return 1;
  }
}
