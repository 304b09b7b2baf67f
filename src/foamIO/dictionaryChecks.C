// The general dictionary helpers of every reader (demDictionaries.H):
// unknown entries, counts, optional dictionaries, model names.
#include "demDictionaries.H"
#include "IOstreams.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

namespace Foam
{
namespace demIO
{

void checkEntries(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        // Keywords starting with '_' are the user's variables for $macro
        // expansion (e.g. the per-test values of cases/okada2007).
        if (e.keyword().size() && e.keyword()[0] == '_') continue;
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << dict.name() << nl << "Valid entries are " << allowed
                << exit(FatalIOError);
        }
    }
}


label readCountOrDefault(const dictionary& dict, const word& key, label deflt, label minValue)
{
    const label n = dict.getOrDefault<label>(key, deflt);
    if (n < minValue)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is " << n
            << "; it must be a whole number of at least " << minValue
            << exit(FatalIOError);
    }
    return n;
}


label readCount(const dictionary& dict, const word& key, label minValue)
{
    // get<> first: a missing entry is reported as missing, not as too small
    dict.get<label>(key);
    return readCountOrDefault(dict, key, 0, minValue);
}


autoPtr<IOdictionary> optionalDictionary(const Time& runTime, const word& name)
{
    // (the case's constant/, not processorN's, in a parallel run)
    const fileName path = runTime.globalPath()/runTime.constant()/name;
    // exists() without the gzip check: a directory of that name counts too
    const bool plain = Foam::exists(path, false);
    if (!plain && !isFile(path + ".gz", false)) return nullptr;

    auto refuse = [&path](const std::string& what)
    {
        FatalIOError("Foam::demIO::optionalDictionary", __FILE__, __LINE__, path, 1)
            << path << " " << what.c_str() << nl
            << "    A file of this name must be a readable OpenFOAM dictionary (FoamFile header,"
            << " class dictionary); remove it to run without it" << exit(FatalIOError);
    };
    if (plain && isDir(path)) refuse("is a directory, not a dictionary file");
    if (plain)
    {
        // Empty and binary files are recognised before the parser sees them,
        // so that the message says so.
        std::ifstream in(path, std::ios::binary);
        char buf[4096];
        in.read(buf, sizeof buf);
        const std::streamsize n = in.gcount();
        bool blank = true, binary = false;
        for (std::streamsize i = 0; i < n; ++i)
        {
            const unsigned char c = static_cast<unsigned char>(buf[i]);
            if (!std::isspace(c)) blank = false;
            if (c == 0 || (c < 32 && !std::isspace(c)) || c == 127) binary = true;
        }
        if (!in.good() && !in.eof()) refuse("cannot be read");
        if (blank) refuse("is empty");
        if (binary) refuse("is binary (control or NUL bytes), not a text dictionary");
    }
    {
        IFstream is(path);
        if (!is.good()) refuse("cannot be opened for reading");
        const token first(is);
        if (!(is.good() && first.isWord() && first.wordToken() == "FoamFile"))
        {
            refuse("has no FoamFile header (the first entry must be FoamFile { ... })");
        }
        const dictionary header(is);
        const word cls = header.getOrDefault<word>("class", word::null);
        if (cls != IOdictionary::typeName)
        {
            refuse("has class '" + cls + "' in its FoamFile header, expected 'dictionary'");
        }
    }
    return autoPtr<IOdictionary>::New
    (
        IOobject(name, runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
}


word readModelName(const dictionary& dict, const word& key, const wordList& valid)
{
    const word name = dict.get<word>(key);
    if (!valid.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " model '" << name << "' in " << dict.name()
            << nl << "Valid " << key << " models are " << valid
            << exit(FatalIOError);
    }
    return name;
}

} // End namespace demIO
} // End namespace Foam
