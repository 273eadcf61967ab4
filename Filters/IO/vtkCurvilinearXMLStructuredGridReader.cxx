// XML structured grid reader whose expat parser has reparse deferral off (see the header).
#include "vtkCurvilinearXMLStructuredGridReader.h"

#include "vtkObjectFactory.h"
#include "vtkXMLDataParser.h"

#include <dlfcn.h>

namespace
{
/// vtkXMLDataParser whose expat parser is told not to defer reparsing.
class NonDeferringDataParser : public vtkXMLDataParser
{
public:
  static NonDeferringDataParser* New();
  vtkTypeMacro(NonDeferringDataParser, vtkXMLDataParser);

protected:
  int CreateParser() override
  {
    const int created = this->Superclass::CreateParser();
    // XML_Bool XML_SetReparseDeferralEnabled(XML_Parser, XML_Bool), expat >= 2.6 and
    // Debian's 2.5.0-1+deb12u2 backport; absent (and not needed) before.
    using SetDeferral = unsigned char (*)(void*, unsigned char);
    static const auto setDeferral =
      reinterpret_cast<SetDeferral>(dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled"));
    if (created && this->Parser && setDeferral)
    {
      setDeferral(this->Parser, 0);
    }
    return created;
  }
};
vtkStandardNewMacro(NonDeferringDataParser);
} // namespace

vtkStandardNewMacro(vtkCurvilinearXMLStructuredGridReader);

//------------------------------------------------------------------------------
void vtkCurvilinearXMLStructuredGridReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = NonDeferringDataParser::New();
}

//------------------------------------------------------------------------------
void vtkCurvilinearXMLStructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
