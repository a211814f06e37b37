agent: {batch_size: 64, min_replay_size: 32}
training: {episodes: .nan}
