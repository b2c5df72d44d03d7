/*---------------------------------------------------------------------------*\
  pcdd — refuse a dictionary entry nobody reads (issue 13)

  OpenFOAM's lookupOrDefault takes the default for an entry that is missing, so a
  misspelt optional entry (`porosty kernel;`, `logIntervall 1;`) would be ignored in
  silence and the run would use the default. checkKnownEntries stops with a
  FatalIOError naming the entry, the dictionary and the entries it knows.
\*---------------------------------------------------------------------------*/

#ifndef pcddKnownEntries_H
#define pcddKnownEntries_H

#include "dictionary.H"
#include "error.H"
#include "wordList.H"

#include <string>

namespace Foam
{
namespace pcddFoam
{

// Every entry of dict must be in known, or end with one of knownSuffixes (e.g. "Coeffs",
// for the sub-dictionaries of models not selected, which OpenFOAM cases keep by custom).
inline void checkKnownEntries
(
    const dictionary& dict,
    const wordList& known,
    const wordList& knownSuffixes = wordList()
)
{
    for (const word& key : dict.toc())
    {
        if (key == "FoamFile" || known.found(key)) continue;
        bool suffix = false;
        for (const word& s : knownSuffixes)
        {
            suffix = suffix
             || (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0);
        }
        if (suffix) continue;
        std::string names;
        for (const word& k : known) names += (names.empty() ? "" : " ") + k;
        for (const word& s : knownSuffixes) names += " <name>" + s;
        FatalIOErrorInFunction(dict)
            << "unknown entry '" << key << "' in " << dict.name()
            << " (known: " << names.c_str() << ")" << exit(FatalIOError);
    }
}

} // End namespace pcddFoam
} // End namespace Foam

#endif
