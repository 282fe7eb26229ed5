// mesh_generator KIND [--NAME VALUE]... -o OUT.obj: one generated mesh (app/meshgen) as
// an OBJ file, the same bytes on every run. The sample scenes' meshes are made with it
// (the commands are in scenes/meshes/README.md):
//   mesh_generator icosphere [--level L] -o OUT.obj                       (default 3)
//   mesh_generator torus-knot [--p P] [--q Q] [--tube R] [--segments S] [--sides N] -o OUT.obj
//                                                          (default 2, 3, 0.35, 256, 24)
//   mesh_generator rounded-cube [--exponent E] [--divisions D] -o OUT.obj (default 6, 16)
// Exit status 0 written, 2 bad arguments, 1 the file cannot be written.
#include "meshgen/Icosphere.h"
#include "meshgen/ObjWriter.h"
#include "meshgen/RoundedCube.h"
#include "meshgen/TorusKnot.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

namespace {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char *usage
    = "usage: mesh_generator icosphere [--level L] -o OUT.obj\n"
      "       mesh_generator torus-knot [--p P] [--q Q] [--tube R] [--segments S] [--sides N] -o OUT.obj\n"
      "       mesh_generator rounded-cube [--exponent E] [--divisions D] -o OUT.obj";

// The options after KIND: "--name value" pairs and "-o path", each given at most once,
// each one of allowed.
struct Arguments {
    std::map<std::string, std::string> values;
    std::string output;

    double number(const std::string &name, double fallback) const
    {
        const auto found = values.find(name);
        if (found == values.end())
            return fallback;
        char *end = nullptr;
        const double value = std::strtod(found->second.c_str(), &end);
        if (found->second.empty() || *end != '\0')
            throw UsageError("--" + name + ": not a number: \"" + found->second + "\"");
        return value;
    }
    int integer(const std::string &name, int fallback) const
    {
        const double value = number(name, fallback);
        if (value != static_cast<double>(static_cast<int>(value)))
            throw UsageError("--" + name + ": not an integer: \"" + values.at(name) + "\"");
        return static_cast<int>(value);
    }
};

Arguments parseArguments(int argc, char **argv, std::initializer_list<const char *> allowed)
{
    Arguments arguments;
    for (int i = 2; i < argc; i += 2) {
        const std::string option = argv[i];
        if (i + 1 >= argc)
            throw UsageError(option + " needs a value");
        const std::string value = argv[i + 1];
        if (option == "-o") {
            arguments.output = value;
            continue;
        }
        bool known = false;
        for (const char *name : allowed)
            known = known || option == std::string("--") + name;
        if (!known)
            throw UsageError("unknown option " + option + " for " + argv[1]);
        if (!arguments.values.emplace(option.substr(2), value).second)
            throw UsageError(option + " is given twice");
    }
    if (arguments.output.empty())
        throw UsageError("-o OUT.obj is required");
    return arguments;
}

rt::GeneratedMesh generate(int argc, char **argv, std::string &output)
{
    const std::string kind = argv[1];
    if (kind == "icosphere") {
        const Arguments a = parseArguments(argc, argv, {"level"});
        output = a.output;
        return rt::icosphere(a.integer("level", 3));
    }
    if (kind == "torus-knot") {
        const Arguments a = parseArguments(argc, argv, {"p", "q", "tube", "segments", "sides"});
        output = a.output;
        rt::TorusKnotShape shape;
        shape.p = a.integer("p", shape.p);
        shape.q = a.integer("q", shape.q);
        shape.tubeRadius = a.number("tube", shape.tubeRadius);
        shape.segments = a.integer("segments", shape.segments);
        shape.sides = a.integer("sides", shape.sides);
        return rt::torusKnot(shape);
    }
    if (kind == "rounded-cube") {
        const Arguments a = parseArguments(argc, argv, {"exponent", "divisions"});
        output = a.output;
        rt::RoundedCubeShape shape;
        shape.exponent = a.number("exponent", shape.exponent);
        shape.divisions = a.integer("divisions", shape.divisions);
        return rt::roundedCube(shape);
    }
    throw UsageError("unknown mesh \"" + kind + "\" (icosphere, torus-knot, rounded-cube)");
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::cerr << usage << std::endl;
        return 2;
    }
    std::string output;
    rt::GeneratedMesh mesh;
    try {
        mesh = generate(argc, argv, output);
    } catch (const UsageError &e) {
        std::cerr << "mesh_generator: " << e.what() << "\n" << usage << std::endl;
        return 2;
    } catch (const std::invalid_argument &e) {
        std::cerr << "mesh_generator: " << e.what() << std::endl;
        return 2;
    }
    try {
        rt::writeObjFile(mesh, output);
    } catch (const std::exception &e) {
        std::cerr << "mesh_generator: " << e.what() << std::endl;
        return 1;
    }
    std::cout << "mesh_generator: wrote " << output << " (" << mesh.description << ")" << std::endl;
    return 0;
}
