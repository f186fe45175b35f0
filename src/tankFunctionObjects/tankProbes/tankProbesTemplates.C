/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankProbes.H"
#include "volFields.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
Foam::List<Type> Foam::functionObjects::tankProbes::sample
(
    const GeometricField<Type, fvPatchField, volMesh>& fld
) const
{
    const label nSensors = names_.size();

    // Each face is counted on one processor only; a processor without a
    // sensor's faces adds exact zeros, so a single-face sensor is exact
    List<Type> sumValues(nSensors, Zero);
    scalarList sumWeights(nSensors, Zero);

    forAll(discFaces_, sensori)
    {
        const List<labelPair>& disc = discFaces_[sensori];
        forAll(disc, i)
        {
            const scalar w = discWeights_[sensori][i];
            sumValues[sensori] +=
                w*fld.boundaryField()[disc[i].first()][disc[i].second()];
            sumWeights[sensori] += w;
        }
    }

    Pstream::listCombineGather(sumValues, plusEqOp<Type>());
    Pstream::listCombineGather(sumWeights, plusEqOp<scalar>());

    List<Type> values(nSensors, Zero);
    if (Pstream::master())
    {
        forAll(values, sensori)
        {
            values[sensori] = sumValues[sensori]/sumWeights[sensori];
        }
    }
    return values;
}


template<class Type>
bool Foam::functionObjects::tankProbes::writeField(const word& fieldName)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    const fieldType* fldPtr = findObject<fieldType>(fieldName);
    if (!fldPtr)
    {
        return false;
    }

    List<Type> values(sample(*fldPtr));

    // Gauge pressure
    const bool gauge = (fieldName == "p");
    if (gauge)
    {
        for (Type& v : values)
        {
            v -= pRef_*pTraits<Type>::one;
        }
    }

    if (Pstream::master())
    {
        const bool isNew = !files_.opened(fieldName);
        OFstream& os = files_.file(fieldName);
        if (isNew)
        {
            OStringStream comment;
            if (gauge)
            {
                comment
                    << "gauge pressure p - pRef, pRef " << pRef_ << " ("
                    << pRefSource_.c_str() << ")";
            }
            else
            {
                comment << "boundary value of " << fieldName;
            }
            if (sensorDiameter_ > 0)
            {
                comment
                    << ", area average over a disc of diameter "
                    << sensorDiameter_;
            }
            writeHeader(os, comment.str());
        }

        files_.writeTime(os);
        for (const Type& v : values)
        {
            os  << ' ';
            if (pTraits<Type>::nComponents == 1)
            {
                os  << setw(files_.precision() + 7);
            }
            os  << v;
        }
        os  << endl;
    }

    return true;
}


// ************************************************************************* //
