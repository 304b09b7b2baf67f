#include "meshDarcyTable.H"

#include "OSspecific.H"
#include "Pstream.H"

#include <charconv>
#include <fstream>
#include <sstream>

namespace Foam
{
namespace poroDem
{

meshDarcyTable::meshDarcyTable(const fileName& dir)
:
    dir_(dir)
{}


void meshDarcyTable::open(const std::vector<std::string>& walls, const bool append, const double upTo)
{
    if (opened()) return;
    opened_ = true;
    if (!Pstream::master()) return;     // (parallel: the master writes it)
    const fileName file(this->file());
    if (append && isFile(file))
    {
        std::ifstream in(file);
        std::ostringstream kept;
        std::string line;
        while (std::getline(in, line))
        {
            if (!line.empty() && line[0] != '#' && std::stod(line) > upTo*(1 + 1e-12)) break;
            kept << line << '\n';
        }
        kept_.reset(new std::string(kept.str()));
        return;
    }
    mkDir(dir_);
    os_.reset(new OFstream(file));
    os_().precision(12);
    os_()
        << "# time pMean pVoidMean voidVolume meshVolume";
    for (const std::string& w : walls) os_() << " load_" << w.c_str();
    for (const std::string& w : walls) os_() << " position_" << w.c_str();
    for (const std::string& w : walls) os_() << " contact_" << w.c_str();
    os_()
        << nl << "# pMean volume-weighted, pVoidMean void-weighted mean excess pressure [Pa];"
        << " volumes [m3]; load_<wall>: the water's compressive normal force on the wall [N];"
        << " position_<wall>: the wall's offset (plane: along its normal; cylinder: radius) [m];"
        << " contact_<wall>: the contacts' compressive normal force on the wall this DEM step [N]"
        << " (the wall's total load is load + contact)" << nl;
}


OFstream& meshDarcyTable::stream()
{
    if (kept_)
    {
        std::ofstream(file(), std::ios::trunc) << *kept_;
        kept_.reset();
        os_.reset(new OFstream(file(), IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true));
        os_().precision(12);
    }
    return os_();
}


void meshDarcyTable::write(const std::vector<double>& row)
{
    if (!Pstream::master()) return;
    // The row formatted at once: to_chars(general, 12) is printf's %.12g,
    // the stream's precision(12) output character for character, without
    // the stream's per-value locale machinery (a row per fluid step)
    std::ostream& os = stream().stdStream();
    line_.resize(row.size()*32 + 1);
    char* p = line_.data();
    char* const end = p + line_.size();
    for (std::size_t i = 0; i < row.size(); ++i)
    {
        if (i) *p++ = ' ';
        p = std::to_chars(p, end, row[i], std::chars_format::general, 12).ptr;
    }
    *p++ = '\n';
    os.write(line_.data(), p - line_.data());
}


void meshDarcyTable::flush()
{
    if (os_) os_().flush();
}

} // End namespace poroDem
} // End namespace Foam
