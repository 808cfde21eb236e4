#!/usr/bin/python3
# Side-by-side comparison of planner settings through mgs_plan on the generated scenarios (one run per query;
# docs/mgs.md "Defaults" shows a use):
#   compare_mgs_settings.py BIN_DIR "LABEL:MGS_PLAN_ARGS" ... -- SCENARIO:FIRST:COUNT ...
# Environment: T = seconds per run (5), MESH = 1 for the meshed Panda (default), 0 for its primitives.
# Prints one line per run (label, scenario, query, OK/--, seconds, counters), then one summary line per label.
import json, subprocess, sys, os, statistics, tempfile
root=os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if len(sys.argv) < 4 or '--' not in sys.argv:
    sys.exit(__doc__ or 'usage: compare_mgs_settings.py BIN_DIR "LABEL:ARGS" ... -- SCENARIO:FIRST:COUNT ...')
args=sys.argv[1:]
binp=args[0]; i=args.index('--')
variants=args[1:i]; sets=args[i+1:]
time_limit=float(os.environ.get('T','5'))
mesh=os.environ.get('MESH','1')=='1'
def robot(sc):
    if sc.startswith('panda'):
        u='panda_mesh.urdf' if mesh else 'panda.urdf'
        return ['--urdf',f'{root}/robots/panda/{u}','--srdf',f'{root}/robots/panda/panda.srdf','--package',f'panda={root}/robots/panda','--end-effector','panda_hand']
    return ['--urdf',f'{root}/robots/ridgeback_ur10e/ridgeback_ur10e.urdf','--srdf',f'{root}/robots/ridgeback_ur10e/ridgeback_ur10e.srdf','--end-effector','tool0']
queries=[]
for s in sets:
    sc,first,count=s.split(':')
    for q in range(int(first),int(first)+int(count)):
        queries.append((sc,q))
res={}
for v in variants:
    label,_,params=v.partition(':')
    rows=[]
    for sc,q in queries:
        d=f'{root}/benchmark_configs/scenarios/{sc}'
        with tempfile.NamedTemporaryFile(suffix='.json') as tf:
            cmd=[f'{binp}/mgs_plan']+robot(sc)+['--scene',f'{d}/scene{q:04d}.yaml','--request',f'{d}/request{q:04d}.yaml','--time',str(time_limit),'--padding','0.01','--json',tf.name]+params.split()
            subprocess.run(cmd,stdout=subprocess.DEVNULL,stderr=subprocess.DEVNULL)
            try: j=json.load(open(tf.name))
            except Exception: j={'exact':False,'planning_time':time_limit,'counters':{}}
        c=j.get('counters',{})
        rows.append((sc,q,j.get('exact'),j.get('planning_time'),int(c.get('expansions INTEGER',0)),int(c.get('state_checks INTEGER',0)),int(c.get('motion_checks INTEGER',0))))
        print(label,sc,q,'OK' if rows[-1][2] else '--', '%.3f'%rows[-1][3], 'exp',rows[-1][4],'sc',rows[-1][5],'mc',rows[-1][6], flush=True)
    res[label]=rows
print()
for label,rows in res.items():
    solved=[r for r in rows if r[2]]
    times=[r[3] if r[2] else time_limit for r in rows]
    print(f'{label:20s} solved {len(solved)}/{len(rows)}  mean time(all) {statistics.mean(times):.3f}  median solved {statistics.median([r[3] for r in solved]) if solved else float("nan"):.3f}  exp/s {sum(r[4] for r in rows)/max(1e-9,sum(r[3] for r in rows)):.0f}')
# Labels NAME/A and NAME/B (the same NAME, e.g. RRTConnect/new and RRTConnect/old) are compared run by run:
# the mean time on the runs both solved, and its ratio A / B (a query listed twice is run twice).
pairs={}
for label in res:
    name,_,side=label.partition('/')
    if side: pairs.setdefault(name,[]).append(label)
if any(len(v)==2 for v in pairs.values()):
    print('\n# planner  solved A  solved B  both  mean time on both (A / B)  ratio   (A, B = the two labels in order)')
def compare(name,A,B):
    both=[(a[3],b[3]) for a,b in zip(A,B) if a[2] and b[2]]
    ta=statistics.mean(x for x,_ in both) if both else float('nan')
    tb=statistics.mean(y for _,y in both) if both else float('nan')
    print(f'# {name:12s} {sum(1 for r in A if r[2]):6d} {sum(1 for r in B if r[2]):9d} {len(both):5d}     {ta:.3f} / {tb:.3f} s            {ta/tb if both else float("nan"):.2f}')
for robot,prefix in (('',''),(' Panda','panda'),(' mobile','mm_')):
    chosen=[(n,l) for n,l in pairs.items() if len(l)==2]
    rows=lambda label: [r for r in res[label] if r[0].startswith(prefix)]
    if prefix and not any(rows(l[0]) for _,l in chosen): continue
    if prefix: print(f'#{robot} queries only:')
    for name,labels in chosen:
        compare(name,rows(labels[0]),rows(labels[1]))
