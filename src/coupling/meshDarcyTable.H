/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshDarcyTable

Description
    meshDarcy's time series postProcessing/meshDarcy/0/meshDarcy.dat: one row
    per fluid step (12 digits) from the start of the coupled stage: time,
    volume- and void-weighted mean p, void and mesh volumes, then for each
    wall that the water loads its compressive normal load from the water,
    its position and the contacts' normal force on it.

    A continued run keeps the header and the rows up to its restart time
    (a run that went further wrote more) and appends; the file is rewritten
    at the first new row, so that a run that stops during start-up leaves it
    as it was. One file per run: a second open() keeps the first.

SourceFiles
    meshDarcyTable.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshDarcyTable_H
#define poroDem_meshDarcyTable_H

#include "OFstream.H"
#include "autoPtr.H"
#include "fileName.H"
#include "wordList.H"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace poroDem
{

class meshDarcyTable
{
    const fileName dir_;

    //- open() called (on every rank; the master alone writes the file)
    bool opened_ = false;
    autoPtr<OFstream> os_;
    //- A continued run's rows, until its first row
    std::unique_ptr<std::string> kept_;
    //- write()'s row buffer (kept: no allocation per row)
    std::vector<char> line_;

    //- The stream, opened (rewritten with the kept rows) when needed
    OFstream& stream();

public:

    //- The table in dir (<case>/postProcessing/meshDarcy/0), not opened yet
    explicit meshDarcyTable(const fileName& dir);

    fileName file() const { return dir_/"meshDarcy.dat"; }

    //- Open: a new file with the header of these walls, or (append, the
    //  file exists) the rows up to time upTo kept; nothing if open
    void open(const std::vector<std::string>& walls, bool append, double upTo);

    bool opened() const { return opened_; }

    //- One row (opened)
    void write(const std::vector<double>& row);

    //- Flush what is written (write times)
    void flush();
};

} // End namespace poroDem
} // End namespace Foam

#endif
