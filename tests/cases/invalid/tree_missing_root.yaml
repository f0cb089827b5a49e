tree: t
description: no root here
