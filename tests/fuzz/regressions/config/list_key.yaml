plugin: nr
[alpha]: 1
