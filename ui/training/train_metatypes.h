#pragma once
// Training's value types as Qt meta-types, so they can cross threads in queued signals.
#include <QMetaType>

#include "agent/train_types.h"

Q_DECLARE_METATYPE(seeker::TrainProgress)
Q_DECLARE_METATYPE(seeker::TrainOutcome)
